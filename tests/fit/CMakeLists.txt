# sylva fit: stacked volumes fitted to synthesized tree silhouettes (alpha and sky/ground backgrounds).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(fit_tests fit_test.cpp)
target_link_libraries(fit_tests PRIVATE sylva_app PkgConfig::STB GTest::gtest_main)
gtest_discover_tests(fit_tests DISCOVERY_TIMEOUT 60)
