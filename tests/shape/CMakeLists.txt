# SPDX-License-Identifier: MIT
hx_test(shape_test
  SOURCES superquadric_test.cpp superquadric_fit_test.cpp shape_fit_test.cpp surface_metrics_test.cpp
  LINKS hx::shape
  LABELS shape)
