# The review pages in a real browser: Debian's Chromium (/usr/bin/chromium, never a downloaded one),
# driven by puppeteer-core from npm, installed into the build tree by the first test from
# package-lock.json. The last test exits 77 (skipped) only when Chromium cannot start.
set(review_dir ${CMAKE_CURRENT_BINARY_DIR})
foreach(file package.json package-lock.json review_test.mjs)
  configure_file(${file} ${review_dir}/${file} COPYONLY)
endforeach()
find_program(AEROFORM_NODE node)
find_program(AEROFORM_NPM npm)
if(NOT AEROFORM_NODE OR NOT AEROFORM_NPM)
  message(STATUS "aeroform: no node or npm; the review pages' browser tests are not set up")
  return()
endif()
add_test(NAME review.InstallPuppeteerCore
         COMMAND sh -c "test -f node_modules/puppeteer-core/package.json || '${AEROFORM_NPM}' ci --no-audit --no-fund"
         WORKING_DIRECTORY ${review_dir})
add_test(NAME review.MakeRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_runs.sh $<TARGET_FILE:aeroform> ${PROJECT_SOURCE_DIR}/scenes ${review_dir}/runs)
add_test(NAME review.PagesInChromium
         COMMAND ${AEROFORM_NODE} ${review_dir}/review_test.mjs ${review_dir}/runs ${review_dir}/screenshots)
set_tests_properties(review.InstallPuppeteerCore PROPERTIES FIXTURES_SETUP review_npm LABELS review TIMEOUT 300)
set_tests_properties(review.MakeRuns PROPERTIES FIXTURES_SETUP review_runs LABELS review TIMEOUT 300)
set_tests_properties(review.PagesInChromium PROPERTIES FIXTURES_REQUIRED "review_npm;review_runs" LABELS review
                     SKIP_RETURN_CODE 77 TIMEOUT 300 COST 30)
