# SPDX-License-Identifier: MIT
hx_test(surface_test
  SOURCES iso_surface_test.cpp gp_surface_test.cpp
  LINKS hx::surface
  LABELS surface)
