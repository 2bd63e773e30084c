# heddle::core: what both halves share (input errors, result files; later geometry, cases, loom cards).
add_library(heddle_core
  core/atomic_file.cpp
  core/read_file.cpp
  harness/loom_card.cpp
  harness/case_reader.cpp
  harness/harness_layout.cpp
  harness/isolated_heddle.cpp
  results/base64.cpp
  results/vtu_writer.cpp
  results/plot_math.cpp
  results/effort_table.cpp
  results/run_summary.cpp
  results/report_svg.cpp
  results/report_html.cpp
)
add_library(heddle::core ALIAS heddle_core)
target_include_directories(heddle_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heddle_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus heddle_options)
# Loom cards from the tools designers use: WIF files and generated 3D interlock weaves.
target_sources(heddle_core PRIVATE harness/wif.cpp harness/weave_generator.cpp)
