# heddle::reduced: the online reduced screener (POD/Galerkin with localized contact correction).
add_library(heddle_reduced reduced_basis.cpp)
add_library(heddle::reduced ALIAS heddle_reduced)
target_include_directories(heddle_reduced PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heddle_reduced PUBLIC heddle::core Eigen3::Eigen PRIVATE heddle_options)
