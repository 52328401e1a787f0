# SPDX-License-Identifier: MIT
# What is known of a touched surface: an implicit surface from the contacts with its
# uncertainty, the free space a finger swept, and its mesh for display.
hx_module(surface
  SOURCES iso_surface.cpp gp_surface.cpp
  PUBLIC_LINKS hx::core)
