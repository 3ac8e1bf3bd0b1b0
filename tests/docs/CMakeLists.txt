# The docs match the project (tests/docs/docs_links_test.cc): relative Markdown links and their
# anchors resolve, cited docs pages and sections exist, docs/models.md documents every model-file
# key, and no file points outside the project. Reads the source tree only: no library.
invoc_test_executable(docs_links_test
  SOURCES docs_links_test.cc)

# The include graph follows the layer order (tests/docs/include_graph_test.cc): reads the
# source tree only.
invoc_test_executable(include_graph_test
  SOURCES include_graph_test.cc)

# Every `invoc …` command README.md and docs/*.md show in a code block runs and exits 0, unless
# its block is marked <!-- illustrative --> (tests/docs/docs_commands_test.cc); runs the built
# invoc through the CLI tests' runner (tests/app/cli_runner.h).
invoc_test_executable(docs_commands_test
  SOURCES docs_commands_test.cc
  LIBS invoc_cli_runner)
