# The scene fuzz target (scene_target.cpp, README.md). With OTMSOIL_LIBFUZZER (clang, make
# fuzz) it links against libFuzzer; otherwise against driver.cpp, a seeded mutation driver
# that ctest runs for a fixed number of cases (label fuzz).
file(GLOB OTMSOIL_FUZZ_SEEDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/input/*.json
     ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.fuzz)

if(OTMSOIL_LIBFUZZER)
  add_executable(otmsoil_fuzz_libfuzzer scene_target.cpp)
  target_compile_options(otmsoil_fuzz_libfuzzer PRIVATE ${OTMSOIL_WARNINGS} -fsanitize=fuzzer)
  target_link_options(otmsoil_fuzz_libfuzzer PRIVATE -fsanitize=fuzzer)
  target_link_libraries(otmsoil_fuzz_libfuzzer PRIVATE otmsoil_core)
  set_target_properties(otmsoil_fuzz_libfuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                          ${CMAKE_BINARY_DIR}/bin)
else()
  add_executable(otmsoil_fuzz_driver driver.cpp scene_target.cpp)
  target_compile_options(otmsoil_fuzz_driver PRIVATE ${OTMSOIL_WARNINGS} ${OTMSOIL_OPT})
  target_link_libraries(otmsoil_fuzz_driver PRIVATE otmsoil_core)
  set_target_properties(otmsoil_fuzz_driver PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                       ${CMAKE_BINARY_DIR}/bin)
  # Deterministic: a fixed seed and number of cases, meshes of at most 2000 nodes (the target
  # allows 1e4; make fuzz runs those), a 2 GB memory limit inside a 4 GiB address space.
  add_test(NAME Fuzz.SceneInputs
           COMMAND otmsoil_fuzz_driver --runs 600 --seed 12 --timeout 120
                   --findings ${CMAKE_BINARY_DIR}/fuzz_findings ${OTMSOIL_FUZZ_SEEDS})
  set_tests_properties(Fuzz.SceneInputs PROPERTIES LABELS fuzz ENVIRONMENT
                       "OMP_NUM_THREADS=1;OTMSOIL_FUZZ_MAX_NODES=2000;OTMSOIL_MEMORY_LIMIT=2e9")
endif()
