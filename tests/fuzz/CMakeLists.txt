# libFuzzer targets for the readers (PLY, XYZ, CLI, SLC), built by scripts/fuzz.sh in
# build-fuzz/ with clang and -DMLSLICE_BUILD_FUZZ=ON (every target then carries
# -fsanitize=fuzzer-no-link,address,undefined).
foreach(format ply xyz cli slc)
  add_executable(fuzz_${format} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE MLSLICE_FUZZ_FORMAT="${format}")
  target_include_directories(fuzz_${format} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${format} PRIVATE mlslice_io)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
