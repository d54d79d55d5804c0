# agent/robot: the robot backend interface and its implementations (sim/: in-process simulator in
# real time; go2/: a Go2 or s2d-sim over DDS with Unitree's topics, built once shared/go2 exists).
add_library(s2d_robot STATIC clock.cpp pacer.cpp sensor_intake.cpp)
target_include_directories(s2d_robot PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_robot PUBLIC s2d_safety s2d_shared opencv_core)

add_library(s2d_robot_sim STATIC sim/sim_backend.cpp)
target_link_libraries(s2d_robot_sim PUBLIC s2d_robot s2d_trial s2d_sim s2d_sim_camera)

if(TARGET s2d_go2)
  file(GLOB S2D_ROBOT_GO2_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/go2/*.cpp)
  add_library(s2d_robot_go2 STATIC ${S2D_ROBOT_GO2_SOURCES})
  target_link_libraries(s2d_robot_go2 PUBLIC s2d_robot s2d_go2 s2d_dds
                        PRIVATE opencv_imgcodecs opencv_videoio fmt::fmt)
endif()
