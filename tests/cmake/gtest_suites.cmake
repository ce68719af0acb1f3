# Run at build time (cmake -P) after a GoogleTest binary links: lists its tests
# and writes a CTest file with one test per suite (`--gtest_filter=Suite.*`),
# each with the given environment. One process per suite, not per case: a
# case's process start (the loader, OpenImageIO's plugins, a Vulkan instance
# with its validation layer) cost ctest more than most cases themselves.
#
#   cmake -D EXE=... -D OUT=... -D ENV=... -D TIMEOUT=... -P gtest_suites.cmake
execute_process(COMMAND "${EXE}" --gtest_list_tests OUTPUT_VARIABLE listing RESULT_VARIABLE rc ERROR_VARIABLE err
                TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --gtest_list_tests failed (${rc}): ${err}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(script "# Written by tests/cmake/gtest_suites.cmake from ${EXE} --gtest_list_tests\n")
set(count 0)
foreach(line IN LISTS lines)
  # A suite's line starts in column one and ends its name with a dot
  # (a typed suite's line adds "  # TypeParam = ...").
  if(line MATCHES "^([^ #][^ ]*)\\.( .*)?$")
    set(suite "${CMAKE_MATCH_1}")
    string(APPEND script "add_test([==[${suite}]==] [==[${EXE}]==] [==[--gtest_filter=${suite}.*]==])\n")
    string(APPEND script "set_tests_properties([==[${suite}]==] PROPERTIES TIMEOUT ${TIMEOUT}")
    if(ENV)
      string(APPEND script " ENVIRONMENT [==[${ENV}]==]")
    endif()
    string(APPEND script ")\n")
    math(EXPR count "${count} + 1")
  endif()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "${EXE} lists no test suite")
endif()
file(WRITE "${OUT}.tmp" "${script}")
file(RENAME "${OUT}.tmp" "${OUT}")
