# Benchmarks that are not part of the product build (they compile heavy CGAL headers).
find_package(CGAL REQUIRED)
if(MLSLICE_BUILD_BENCH)
  add_executable(mlslice_bench_poisson poisson_vs_mlslice.cpp)
  target_link_libraries(mlslice_bench_poisson PRIVATE mlslice_core mlslice_io CGAL::CGAL TBB::tbb)
  target_compile_definitions(mlslice_bench_poisson PRIVATE CGAL_LINKED_WITH_TBB)
endif()

# The real-part corpus harness (bench/corpus.sh, and tests/apps/cli_corpus_test.cpp):
# truth from meshes, comparison, Poisson route.
add_executable(mlslice_corpus corpus_tool.cpp)
target_link_libraries(mlslice_corpus PRIVATE CGAL::CGAL TBB::tbb Eigen3::Eigen)
target_compile_definitions(mlslice_corpus PRIVATE CGAL_LINKED_WITH_TBB CGAL_EIGEN3_ENABLED)
