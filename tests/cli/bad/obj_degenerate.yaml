# A bad input for the command-line tests (tests/cli/CMakeLists.txt, docs/reliability.md).
scene:
  tile: [1, 1]
  mesh: {file: degenerate.obj}
