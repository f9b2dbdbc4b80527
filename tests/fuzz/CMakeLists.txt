# Fuzz targets (issue 15). Each target_<t>.cpp defines LLVMFuzzerTestOneInput.
#  - Always: fuzz_regress_<t> links the target with regression_main.cpp (no libFuzzer)
#    and ctest replays the seed corpus (fuzz.<t>.seeds) and every saved finding in
#    regressions/<t>/ (fuzz.<t>.regressions). Findings of known bugs that are not fixed
#    yet wait in regressions/<t>/pending/, which ctest does not run.
#  - With -DCONTOURLAB_BUILD_FUZZ=ON (preset "fuzz": clang, -fsanitize=fuzzer-no-link,
#    address,undefined on the whole build): fuzz_<t> links libFuzzer; run them with
#    packaging/fuzz.sh SECONDS.
option(CONTOURLAB_BUILD_FUZZ "Build the libFuzzer targets (clang; see packaging/fuzz.sh)" OFF)

set(src ${PROJECT_SOURCE_DIR})
# Seeds: the inputs of our own tests and the shipped examples, by target.
set(seeds_gcode ${src}/tests/cli/gcode/programs/*.ngc ${src}/tests/cli/gcode/programs/errors/*
    ${src}/tests/data/gcode/* ${src}/resources/scenarios/*/*.ngc)
set(seeds_scenario ${src}/resources/scenarios/*.json ${src}/resources/scenarios/*/*.json
    ${src}/tests/cli/run/cases/*.json ${src}/tests/cli/study/cases/base.json ${src}/tests/gui/smoke/*.json)
set(seeds_dxf ${src}/tests/data/dxf/*.dxf ${src}/resources/scenarios/*/*.dxf)
set(seeds_csv ${src}/tests/data/csv/*.csv ${src}/resources/scenarios/*/*.csv)
set(seeds_study ${src}/tests/cli/study/cases/*.study.json ${src}/resources/scenarios/*/*.study.json)
set(seeds_capture ${src}/tests/fuzz/seeds/capture/* ${src}/tests/cli/capture/cases/*.csv ${src}/resources/captures/*.csv)

set(CONTOURLAB_FUZZ_TARGETS gcode scenario dxf csv study capture)
# Only the areas a target reaches, so building one fuzzer does not build the whole core.
set(libs_gcode cl_gcode)
set(libs_dxf cl_gcode)
set(libs_csv cl_gcode)
set(libs_scenario cl_io)
set(libs_study cl_study)
set(libs_capture cl_capture)
foreach(t IN LISTS CONTOURLAB_FUZZ_TARGETS)
  file(GLOB seed_files LIST_DIRECTORIES false CONFIGURE_DEPENDS ${seeds_${t}})
  if(t STREQUAL "scenario")
    list(FILTER seed_files EXCLUDE REGEX "\\.study\\.json$")
  endif()
  list(SORT seed_files)
  # packaging/fuzz.sh copies these into the corpus folder of the target.
  string(REPLACE ";" "\n" seed_lines "${seed_files}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${t}.txt "${seed_lines}\n")

  add_executable(fuzz_regress_${t} fuzz_${t}.cpp regression_main.cpp)
  target_link_libraries(fuzz_regress_${t} PRIVATE ${libs_${t}})
  target_compile_definitions(fuzz_regress_${t} PRIVATE CONTOURLAB_SOURCE_DIR="${src}")
  contourlab_warnings(fuzz_regress_${t})
  add_test(NAME fuzz.${t}.seeds COMMAND fuzz_regress_${t} ${seed_files})
  set_tests_properties(fuzz.${t}.seeds PROPERTIES LABELS fuzz TIMEOUT 300)
  file(GLOB found LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}/*)
  list(FILTER found EXCLUDE REGEX "/(README[^/]*|\\.[^/]*)$")
  if(found)
    add_test(NAME fuzz.${t}.regressions COMMAND fuzz_regress_${t} ${found})
    set_tests_properties(fuzz.${t}.regressions PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()

  if(CONTOURLAB_BUILD_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${libs_${t}})
    target_compile_definitions(fuzz_${t} PRIVATE CONTOURLAB_SOURCE_DIR="${src}")
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
if(CONTOURLAB_BUILD_FUZZ)
  add_custom_target(fuzz_all)
  foreach(t IN LISTS CONTOURLAB_FUZZ_TARGETS)
    add_dependencies(fuzz_all fuzz_${t})
  endforeach()
endif()
