# A bad input for the command-line tests (tests/cli/CMakeLists.txt, docs/reliability.md).
scene:
  tile: [1, 1]
  plants:
    - {model: grammar, grammar: ../../unit/lsystem/bad_syntax.lsys, count: 1}
