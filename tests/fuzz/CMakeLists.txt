# Fuzz targets of every loader (README.md here). With SUSPENSION_FUZZ=ON (clang only, its
# own build folder) each becomes a libFuzzer executable fuzz_<name>; in every build each
# is also linked with replay_main.cpp into fuzz_<name>_replay and run by CTest on the
# committed seed corpus (corpus/<name>) and the inputs of past crashes (regressions/<name>).
set(fuzz_pd_scene_libraries suspension_run suspension_pd suspension_sph suspension_common)
set(fuzz_sph_scene_libraries suspension_run suspension_pd suspension_sph suspension_common)
set(fuzz_campaign_scene_libraries suspension_campaign suspension_run suspension_pd suspension_sph suspension_common)
set(fuzz_frac1d_scene_libraries suspension_frac1d_io suspension_common)
set(fuzz_closure_file_libraries suspension::closure)
set(fuzz_table_libraries suspension::closure)
set(fuzz_table_hdf5_libraries suspension::closure suspension_common)
set(fuzz_c_api_libraries suspension::closure)
set(fuzz_targets pd_scene sph_scene campaign_scene frac1d_scene closure_file table table_hdf5 c_api)

foreach(name IN LISTS fuzz_targets)
  set(libraries ${fuzz_${name}_libraries})
  if(name MATCHES "scene$" AND NOT TARGET suspension_pd)
    continue()
  endif()
  if(SUSPENSION_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${libraries})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    suspension_target_defaults(fuzz_${name})
  endif()
  add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${libraries})
  suspension_target_defaults(fuzz_${name}_replay)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name}_replay ${inputs})
  # libhdf5's own leaks on malformed files are not ours (lsan.supp; the sanitizer build).
  # allocator_may_return_null: libhdf5 mallocs sizes read from a damaged file's metadata
  # (H5C_protect); outside ASan malloc returns NULL and libhdf5 reports an error, which is
  # what a user gets, so the sanitizer must let it (our own code's implausible sizes are
  # refused before allocating; a std::bad_alloc escaping still fails the target).
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 120
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1")
endforeach()
