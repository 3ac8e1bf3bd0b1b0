# report/: the writers (issue 18). trajectory.csv's columns.
invoc_test_executable(report_files_test
  SOURCES trajectory_csv_test.cc
  LIBS invoc::report)
