# heddle::full: the reference finite element model (beam element, solver, verification cases).
add_library(heddle_full
  beam/section.cpp
  beam/section_law.cpp
  beam/director_strain.cpp
  beam/beam_element.cpp
  model/beam_model.cpp
  model/beam_term.cpp
  model/loads.cpp
  solver/block_sparsity.cpp
  solver/gmres.cpp
  solver/block_lu.cpp
  solver/linear_solver.cpp
  solver/static_problem.cpp
  solver/newton.cpp
  solver/load_path.cpp
  contact/broad_phase.cpp
  contact/normal_law.cpp
  contact/friction_law.cpp
  contact/contact_element.cpp
  contact/contact_detection.cpp
  contact/contact_term.cpp
  verify/elastica.cpp
  verify/beam_cases.cpp
  verify/contact_cases.cpp
  harness/harness_terms.cpp
  harness/harness_simulation.cpp
  harness/harness_vtu.cpp
  harness/harness_checkpoint.cpp
  harness/split_simulation.cpp
  verify/heddle_case.cpp
)
add_library(heddle::full ALIAS heddle_full)
target_include_directories(heddle_full PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(heddle_full
  PUBLIC heddle::core Eigen3::Eigen Threads::Threads
  PRIVATE SuiteSparse::CHOLMOD SuiteSparse::UMFPACK SuiteSparse::KLU heddle_options)
