# SPDX-License-Identifier: MIT
# What a person opens (ARCHITECTURE.md): floorplan.svg, house.glb/obj, report.html, and what
# `omnihouse view` may serve. A layer above io, whose file writing (json_fields.h) it uses.
omnihouse_add_library(report
  SOURCES
    floorplan_svg.cc
    house_model.cc
    report_html.cc
    served_files.cc
    evidence.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_layout Eigen3::Eigen opencv_core
  PRIVATE_DEPS omnihouse_io nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc spdlog::spdlog TinyGLTF::TinyGLTF
)
omnihouse_add_test(report floorplan_svg_test DEPS omnihouse_io omnihouse_sim nlohmann_json::nlohmann_json)
omnihouse_add_test(report house_model_test DEPS omnihouse_io nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
omnihouse_add_test(report report_html_test)
omnihouse_add_test(report served_files_test DEPS omnihouse_io nlohmann_json::nlohmann_json)
omnihouse_add_test(report evidence_test DEPS ${OpenCV_LIBS})
