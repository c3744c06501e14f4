# Module unit tests are built beside their modules (harness/CMakeLists.txt).
# This folder holds the end-to-end tests: the real command, real renderer,
# real shaders, with their cases as data.
file(GLOB SHADERGRADE_E2E_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
if(SHADERGRADE_E2E_TESTS)
  add_executable(shadergrade_e2e_tests ${SHADERGRADE_E2E_TESTS})
  target_link_libraries(shadergrade_e2e_tests PRIVATE shadergrade_lib GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json PkgConfig::ARCHIVE)  # the tests write archives themselves
  target_compile_options(shadergrade_e2e_tests PRIVATE ${SHADERGRADE_WARNINGS})
  # What the unit tests share with these (support/: the archive writer).
  target_include_directories(shadergrade_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(shadergrade_e2e_tests PRIVATE
    SHADERGRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADERGRADE_BINARY="$<TARGET_FILE:shadergrade>"
    SHADERGRADE_TEST_CACHE="${CMAKE_BINARY_DIR}/e2e-reference-cache"
    SHADERGRADE_ARTIFACTS="${CMAKE_BINARY_DIR}/artifacts")
  add_dependencies(shadergrade_e2e_tests shadergrade)
  gtest_discover_tests(shadergrade_e2e_tests DISCOVERY_TIMEOUT 120
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS e2e)
endif()

# Calibration: both catalogues against the tolerances, on every public and
# hidden scene, across renderer configurations. Bakes made with softpipe
# and with llvmpipe at 128-bit vectors stand in for a tutor's machine that
# differs from the student's; the reverse direction renders the student
# with those configurations against the committed (llvmpipe, 256-bit)
# baked images. Each report lands in build/calibration/ and `make test`
# prints its summary, so an eroding margin shows before it fails.
set(SG_REQUIRED_MARGIN 2)

# Every sheet under exercises/ with its grading file: adding a sheet adds
# its calibration tests.
file(GLOB SG_SHEET_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/exercises/*/sheet.toml)
set(SG_SHEETS)
foreach(spec ${SG_SHEET_SPECS})
  get_filename_component(dir ${spec} DIRECTORY)
  get_filename_component(sheet ${dir} NAME)
  if(EXISTS ${PROJECT_SOURCE_DIR}/grading/${sheet}.toml)
    list(APPEND SG_SHEETS ${sheet})
  endif()
endforeach()
list(SORT SG_SHEETS)

foreach(sheet ${SG_SHEETS})
  # Sheet 1's tests keep their names; each further sheet's carry its id.
  if(sheet STREQUAL sheet1)
    set(prefix calibration)
  else()
    set(prefix calibration.${sheet})
  endif()
  set(SG_CALIBRATION ${CMAKE_BINARY_DIR}/calibration/${sheet})
  set(SG_ALTERNATIVES ${PROJECT_SOURCE_DIR}/tests/data/alternatives/${sheet}/alternatives.toml)

  add_test(NAME ${prefix}.bake-softpipe
           COMMAND shadergrade bake --sheet grading/${sheet}.toml --no-mistakes --driver softpipe
                   --out ${SG_CALIBRATION}/softpipe
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${prefix}.bake-softpipe PROPERTIES
    FIXTURES_SETUP sg_${sheet}_softpipe_images ENVIRONMENT GALLIUM_DRIVER=softpipe
    LABELS calibration)

  add_test(NAME ${prefix}.bake-llvmpipe-128
           COMMAND shadergrade bake --sheet grading/${sheet}.toml --no-mistakes
                   --out ${SG_CALIBRATION}/llvmpipe-128
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${prefix}.bake-llvmpipe-128 PROPERTIES
    FIXTURES_SETUP sg_${sheet}_lp128_images ENVIRONMENT LP_NATIVE_VECTOR_WIDTH=128
    LABELS calibration)

  # The same references through EGL (on llvmpipe, like OSMesa here).
  add_test(NAME ${prefix}.bake-egl
           COMMAND shadergrade bake --sheet grading/${sheet}.toml --no-mistakes --backend egl
                   --out ${SG_CALIBRATION}/egl
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${prefix}.bake-egl PROPERTIES
    FIXTURES_SETUP sg_${sheet}_egl_images ENVIRONMENT LIBGL_ALWAYS_SOFTWARE=1 LABELS calibration)

  add_test(NAME ${prefix}.llvmpipe
           COMMAND shadergrade calibrate --sheet grading/${sheet}.toml
                   --alternatives ${SG_ALTERNATIVES}
                   --reference-images softpipe=${SG_CALIBRATION}/softpipe
                   --reference-images llvmpipe-128=${SG_CALIBRATION}/llvmpipe-128
                   --reference-images egl=${SG_CALIBRATION}/egl
                   --out ${SG_CALIBRATION}/out-llvmpipe --report ${SG_CALIBRATION}/llvmpipe.txt
                   --require-margin ${SG_REQUIRED_MARGIN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${prefix}.llvmpipe PROPERTIES
    FIXTURES_REQUIRED "sg_${sheet}_softpipe_images;sg_${sheet}_lp128_images;sg_${sheet}_egl_images"
    LABELS calibration)

  # The students' side on other configurations, against the committed baked
  # images (OSMesa, llvmpipe, 256-bit): egl is a student whose Mesa has no
  # OSMesa.
  foreach(config softpipe llvmpipe-128 egl)
    set(backend auto)
    if(config STREQUAL softpipe)
      set(env GALLIUM_DRIVER=softpipe)
    elseif(config STREQUAL egl)
      set(env LIBGL_ALWAYS_SOFTWARE=1)  # llvmpipe, as the images were made, even beside a GPU
      set(backend egl)
    else()
      set(env LP_NATIVE_VECTOR_WIDTH=128)
    endif()
    add_test(NAME ${prefix}.student-on-${config}
             COMMAND shadergrade calibrate --sheet exercises/${sheet} --baked --backend ${backend}
                     --alternatives ${SG_ALTERNATIVES}
                     --out ${SG_CALIBRATION}/out-${config}
                     --report ${SG_CALIBRATION}/${config}.txt
                     --require-margin ${SG_REQUIRED_MARGIN}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${prefix}.student-on-${config} PROPERTIES
      ENVIRONMENT ${env} LABELS calibration)
  endforeach()
endforeach()

# `new-sheet` as a tutor uses it: the sheet it writes, baked, passes the
# conformance suite and the calibration margin as it stands, in a course
# folder of its own.
set(SG_SCAFFOLD ${CMAKE_BINARY_DIR}/scaffold-course)
add_test(NAME scaffold.course
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DCOURSE=${SG_SCAFFOLD}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/scaffold/course.cmake)
add_test(NAME scaffold.new-sheet
         COMMAND shadergrade new-sheet exercises/demo --title "Demo: diffuse lighting"
         WORKING_DIRECTORY ${SG_SCAFFOLD})
add_test(NAME scaffold.bake
         COMMAND shadergrade bake --sheet exercises/demo
         WORKING_DIRECTORY ${SG_SCAFFOLD})
set_tests_properties(scaffold.course PROPERTIES FIXTURES_SETUP sg_scaffold_course LABELS e2e)
set_tests_properties(scaffold.new-sheet PROPERTIES
  FIXTURES_REQUIRED sg_scaffold_course FIXTURES_SETUP sg_scaffold_sheet LABELS e2e)
set_tests_properties(scaffold.bake PROPERTIES
  FIXTURES_REQUIRED "sg_scaffold_course;sg_scaffold_sheet" FIXTURES_SETUP sg_scaffold_baked
  LABELS e2e)
if(TARGET shadergrade_e2e_tests)
  add_test(NAME scaffold.conformance
           COMMAND shadergrade_e2e_tests --gtest_filter=*Conformance*
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scaffold.conformance PROPERTIES
    ENVIRONMENT SHADERGRADE_COURSE=${SG_SCAFFOLD}
    FIXTURES_REQUIRED "sg_scaffold_course;sg_scaffold_sheet;sg_scaffold_baked" LABELS e2e)
endif()
add_test(NAME scaffold.calibrate
         COMMAND shadergrade calibrate --sheet grading/demo.toml
                 --alternatives tests/data/alternatives/demo/alternatives.toml
                 --out calibration --report calibration/llvmpipe.txt
                 --require-margin ${SG_REQUIRED_MARGIN}
         WORKING_DIRECTORY ${SG_SCAFFOLD})
set_tests_properties(scaffold.calibrate PROPERTIES
  FIXTURES_REQUIRED "sg_scaffold_course;sg_scaffold_sheet;sg_scaffold_baked" LABELS e2e)
