# arsurf_scene: built-in synthetic Kinect-like frames with ground truth (ray cast in code, no files). Core only.
arsurf_module(scene
  SOURCES src/builtin.cpp src/scene_spec.cpp src/ray_caster.cpp src/shading.cpp
          src/room_scene.cpp src/clutter_scene.cpp src/fixture_scenes.cpp src/world.cpp src/intersect.cpp src/models.cpp
  PUBLIC arsurf::core)
