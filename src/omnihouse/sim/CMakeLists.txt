# SPDX-License-Identifier: MIT
omnihouse_add_library(sim
  SOURCES
    hardware.cc
    calibration_object.cc
    room.cc
    room_generator.cc
    room_realism.cc
    simulated_vehicle.cc
    simulated_camera_pair.cc
    renderer.cc
    calibration_scene.cc
  PUBLIC_DEPS omnihouse_camera omnihouse_odometry omnihouse_robot omnihouse_geometry
  PRIVATE_DEPS ${OpenCV_LIBS}
)
omnihouse_add_test(sim hardware_test)
omnihouse_add_test(sim calibration_object_test)
omnihouse_add_test(sim simulated_vehicle_test)
omnihouse_add_test(sim room_test)
omnihouse_add_test(sim room_generator_test)
omnihouse_add_test(sim room_realism_test)
omnihouse_add_test(sim renderer_test DEPS ${OpenCV_LIBS})
omnihouse_add_test(sim calibration_scene_test DEPS ${OpenCV_LIBS})
omnihouse_add_test(sim simulated_camera_pair_test DEPS ${OpenCV_LIBS})
omnihouse_add_test(sim wall_distance_test DEPS ${OpenCV_LIBS})
