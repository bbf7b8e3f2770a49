find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast, no long physics runs; also built under the sanitizers in CI.
file(GLOB OTMSOIL_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(otmsoil_unit_tests ${OTMSOIL_UNIT_TESTS})
target_compile_options(otmsoil_unit_tests PRIVATE ${OTMSOIL_WARNINGS} ${OTMSOIL_OPT})
target_link_libraries(otmsoil_unit_tests PRIVATE otmsoil_core GTest::gtest_main)
target_compile_definitions(otmsoil_unit_tests PRIVATE
  OTMSOIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OTMSOIL_BINARY="$<TARGET_FILE:otmsoil>")
add_dependencies(otmsoil_unit_tests otmsoil)
# One OpenMP thread per test: ctest runs tests side by side, and spinning OpenMP threads on
# an oversubscribed machine slow everything down. Tests that compare thread counts set them.
gtest_discover_tests(otmsoil_unit_tests PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60)

# Physics tests: coarse versions of the validation cases (seconds to a few minutes each).
file(GLOB OTMSOIL_PHYSICS_TESTS CONFIGURE_DEPENDS physics/*.cpp)
add_executable(otmsoil_physics_tests ${OTMSOIL_PHYSICS_TESTS})
target_compile_options(otmsoil_physics_tests PRIVATE ${OTMSOIL_WARNINGS} ${OTMSOIL_OPT})
target_link_libraries(otmsoil_physics_tests PRIVATE otmsoil_core GTest::gtest_main)
target_compile_definitions(otmsoil_physics_tests PRIVATE
  OTMSOIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OTMSOIL_BINARY="$<TARGET_FILE:otmsoil>")
add_dependencies(otmsoil_physics_tests otmsoil)
gtest_discover_tests(otmsoil_physics_tests PROPERTIES LABELS physics
                     ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
