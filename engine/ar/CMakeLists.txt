# arsurf_ar: AR placement on detected surfaces (RANSAC plane fits, ARCore-style frames) and the augmented cloud
# (model sampling, combination, reprojection). PCL (its k-d tree) stays PRIVATE in augment.cpp.
arsurf_module(ar
  SOURCES src/placement.cpp src/spots.cpp src/augment.cpp
  PUBLIC arsurf::core)
arsurf_use_pcl(arsurf_ar)
