# Fails if a folder includes what its layer may not (docs/architecture.md, "Layering rules"), or a test
# name would be taken for an option (below):
#   core/      Eigen and the standard library only
#   toolpath/  core/ and Clipper; never io/ or CGAL
#   io/        never toolpath/; CGAL only in .cpp files, never in a header
#   any header outside io/*.cpp: no CGAL or Clipper type
set(failures "")
function(check folder pattern what)
  file(GLOB_RECURSE files "${ROOT}/${folder}/*.hpp" "${ROOT}/${folder}/*.cpp" "${ROOT}/${folder}/*.h")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line IN LISTS lines)
      if(line MATCHES "${pattern}")
        set(failures "${failures}\n  ${f}: ${line}  (${what})" PARENT_SCOPE)
      endif()
    endforeach()
  endforeach()
endfunction()

check(core "CGAL|clipper|boost|tbb|\"io/|\"toolpath/|\"apps/" "core/ may use Eigen and the standard library only")
check(toolpath "CGAL|\"io/|\"apps/" "toolpath/ may use core/ and Clipper only")
check(io "\"toolpath/|\"apps/|clipper" "io/ never includes toolpath/ or apps/")
file(GLOB headers "${ROOT}/io/*.hpp" "${ROOT}/core/*.hpp" "${ROOT}/toolpath/*.hpp" "${ROOT}/apps/*.hpp")
foreach(f IN LISTS headers)
  file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(line MATCHES "CGAL|clipper")
      set(failures "${failures}\n  ${f}: ${line}  (no CGAL or Clipper type in a header)")
    endif()
  endforeach()
endforeach()

# Catch2 test names must not start with '-': ctest passes them to the test binary, which
# takes them for options (a CI run failed that way twice).
file(GLOB_RECURSE test_sources "${ROOT}/tests/*_test.cpp")
foreach(f IN LISTS test_sources)
  file(STRINGS "${f}" lines REGEX "TEST_CASE\\(\"-")
  foreach(line IN LISTS lines)
    set(failures "${failures}\n  ${f}: ${line}  (a test name starting with '-')")
  endforeach()
endforeach()

if(failures)
  message(FATAL_ERROR "layering violations:${failures}")
endif()
message(STATUS "layering: ok")
