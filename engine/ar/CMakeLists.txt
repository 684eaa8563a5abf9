# arsurf_ar: AR placement on detected surfaces (RANSAC plane fits, ARCore-style frames). Eigen only.
arsurf_module(ar
  SOURCES src/placement.cpp
  PUBLIC arsurf::core)
