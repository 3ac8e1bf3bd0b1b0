# report/: the writers (issue 18). trajectory.csv's columns; the spy plots' SVG (spy_plot_test.cc).
invoc_test_executable(report_files_test
  SOURCES trajectory_csv_test.cc spy_plot_test.cc
  LIBS invoc::report)

# The reports of a solve, an identify, a sweep, the kitchen pipeline and a transfer rendered in
# headless Chromium: each page's self-check of its figures, no console message, a screenshot
# (kept in build/tests/report/browser/ as CI artefacts). Skipped (77) without chromium.
add_test(NAME report.browser_reports
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_report_test.sh $<TARGET_FILE:invoc>
                 ${INVOC_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(report.browser_reports PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# weights.svg (report/weight_uncertainty_result.h): the ternary plot's ellipse is the linearised
# 95 % region of result.json's covariance.
invoc_test_executable(report_weights_svg_test
  SOURCES weights_svg_test.cc
  LIBS invoc::report)

# result.json's hand_path.human_line_deviation_relative of a transfer (issue 16).
invoc_test_executable(report_transfer_hand_path_test
  SOURCES transfer_hand_path_test.cc
  LIBS invoc::report)
