# s2d_sim_camera: the simulated Go2's front camera (model, floor texture, ground-plane rendering).
add_library(s2d_sim_camera STATIC
  camera_model.cpp
  camera_geometry.cpp
  floor_texture.cpp
  render_camera.cpp
)
target_include_directories(s2d_sim_camera PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_sim_camera PUBLIC s2d_shared opencv_core opencv_imgproc
                                     PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
# The per-pixel loops are the lockstep simulation's hottest code; -O3 vectorises the shading pass
# (measured ~12% faster than the default -O2 of RelWithDebInfo, see README).
set_source_files_properties(render_camera.cpp PROPERTIES COMPILE_OPTIONS "-O3")
