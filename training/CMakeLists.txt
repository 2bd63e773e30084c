# heddle::training: offline snapshot generation and basis construction.
add_library(heddle_training pod.cpp)
add_library(heddle::training ALIAS heddle_training)
target_include_directories(heddle_training PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heddle_training PUBLIC heddle::core heddle::reduced Eigen3::Eigen PRIVATE heddle_options)
