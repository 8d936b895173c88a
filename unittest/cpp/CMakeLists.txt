find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(sphexlo_unittests
  test_kernel.cpp test_eos.cpp test_strength.cpp test_tensor.cpp test_material.cpp test_failure.cpp
  test_mirror.cpp test_stress_update.cpp test_pair_interaction.cpp test_material_fuzz.cpp
  test_friction.cpp test_pair_block.cpp test_footprint.cpp test_pair_sums.cpp
  test_compatible_energy.cpp)
target_link_libraries(sphexlo_unittests PRIVATE sphexlo_core GTest::gtest GTest::gtest_main)
# the shipped material files are read from the source tree
target_compile_definitions(sphexlo_unittests PRIVATE SPHEXLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sphexlo_unittests PRIVATE -Wall -Wextra)
  # as the plugin: the block loop of test_pair_block.cpp is the vector code the plugin runs
  target_compile_options(sphexlo_unittests PRIVATE -fopenmp-simd -fno-math-errno -fno-trapping-math)
endif()
gtest_discover_tests(sphexlo_unittests)
