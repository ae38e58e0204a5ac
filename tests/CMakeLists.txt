# tests/ mirrors the source tree; labels: unit (anywhere), cli (runs the program)
function(aeroform_test name)
  # COST: ctest starts the costliest first; a clean build has no timings of its own, and a
  # minutes-long test started last runs alone on one core
  cmake_parse_arguments(T "" "LABEL;COST" "SOURCES;LIBS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main aeroform_flags)
  target_compile_definitions(${name} PRIVATE AEROFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             AEROFORM_BINARY="$<TARGET_FILE:aeroform>")
  set(env "")
  if(AEROFORM_SANITIZE)
    # intercept_tls_get_addr=0: GCC 12's __tls_get_addr interceptor takes a dynamic TLS block that
    # happens to start 16 bytes into a page for a pre-2.25 glibc header and reads garbage from it, so
    # LeakSanitizer's tracer now and then dies at exit (Mesa's driver has dynamic TLS). With it off,
    # leaks are still found; pointers held only in dynamic TLS would show as leaks, not hide them.
    # (a common flag, so LSAN_OPTIONS carries it: gtest_discover_tests keeps one ENVIRONMENT entry)
    set(env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} ENVIRONMENT "${env}" COST ${T_COST} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(family/drift)
if(AEROFORM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# the installed program, the consumer project and the Debian packages (not under the sanitizers:
# they test the install, not the code)
if(NOT AEROFORM_SANITIZE)
  add_test(NAME install.RunsWithTheSourceHiddenAndLinksAConsumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  add_test(NAME package.DebInstallsOnAFreshDebianAndRendersTheDemo
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
  set_tests_properties(install.RunsWithTheSourceHiddenAndLinksAConsumer package.DebInstallsOnAFreshDebianAndRendersTheDemo
                       PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 900)
  set_tests_properties(package.DebInstallsOnAFreshDebianAndRendersTheDemo PROPERTIES COST 1000)
  set_tests_properties(install.RunsWithTheSourceHiddenAndLinksAConsumer PROPERTIES COST 200)
  # the review pages' script in Chromium (the page's C++ side is tested in both trees)
  add_subdirectory(review)
endif()

# the Python module, with the interpreter it was built for (docs/python.md); one ctest entry per file
if(AEROFORM_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME python.${stem} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python.${stem} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;AEROFORM_SOURCE_DIR=${PROJECT_SOURCE_DIR};AEROFORM_BINARY=$<TARGET_FILE:aeroform>")
  endforeach()
endif()

# every citation of docs/models.md (and every X.md) in the project resolves inside it
add_test(NAME docs.EveryCitationResolves COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/citations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.EveryCitationResolves PROPERTIES LABELS unit)
# no function in engine/ or render/ over about 80 lines (90 with the signature and the brace)
add_test(NAME docs.NoFunctionOver80Lines COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/function_length.py ${PROJECT_SOURCE_DIR} 80)
set_tests_properties(docs.NoFunctionOver80Lines PROPERTIES LABELS unit)
add_test(NAME docs.DocumentsCarryNoHistory COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/no_history.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.DocumentsCarryNoHistory PROPERTIES LABELS unit)
# the family seam: the toy family named only on its registration lines, the core naming no family
add_test(NAME docs.TheFamilySeamHolds COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/family_seam.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.TheFamilySeamHolds PROPERTIES LABELS unit)
add_test(NAME docs.OneWayToFail COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/error_styles.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.OneWayToFail PROPERTIES LABELS unit)
add_test(NAME docs.TheReadmePictureIsTheDemosFrame300
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_image.sh $<TARGET_FILE:aeroform> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.TheReadmePictureIsTheDemosFrame300 PROPERTIES LABELS golden)
