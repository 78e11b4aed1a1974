# The report pages in a browser (issue 17): pds_compare, pds_fit and pds_diagnose on the sample
# drops and pds_sweep on a small study; every page of each run screenshot in headless Chromium
# (Debian package chromium) and checked for broken images, empty plots and links
# (test/report/test_report_pages.py).
add_test(NAME report_pages
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/report/test_report_pages.py
    --bin ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION} --source ${PROJECT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_pages PROPERTIES TIMEOUT 300)
