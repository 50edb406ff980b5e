find_package(Catch2 2 REQUIRED)
# One test executable for the unit tests (template instantiation kept in few
# translation units), picked up by glob so new test files need no edit here.
file(GLOB HVI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(hvi_tests main.cpp ${HVI_TEST_SOURCES})
target_link_libraries(hvi_tests PRIVATE hvi_dev Catch2::Catch2)
target_compile_definitions(hvi_tests PRIVATE HVI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(Catch)
# Passive OpenMP waiting: spinning threads are very slow on a loaded 2-core machine.
catch_discover_tests(hvi_tests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
add_subdirectory(fuzz)
