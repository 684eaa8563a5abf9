# arsurf_io: PCD / PLY / RGB-D readers, glTF models, labelled PLY / PCD writers, the JSON style and the surfaces
# JSON, PNG images.
# PCL, libtiff, stb and tinygltf stay PRIVATE.
arsurf_module(io
  SOURCES src/cloud_io.cpp src/file_access.cpp src/pcd_header.cpp src/ply_header.cpp src/blob_to_cloud.cpp
          src/pcl_readers.cpp src/image_io.cpp src/intrinsics_file.cpp src/rgbd_reader.cpp
          src/outputs.cpp src/labelled_writers.cpp src/json_style.cpp src/surfaces_json.cpp src/png_io.cpp
          src/gltf_reader.cpp src/gltf_writer.cpp src/sequence.cpp src/openni2_device.cpp src/image_grid.cpp
  PUBLIC arsurf::core nlohmann_json::nlohmann_json  # json_style.h: the commands build their JSON with it
  PRIVATE PkgConfig::TIFF PkgConfig::STB)
arsurf_use_pcl(arsurf_io)
