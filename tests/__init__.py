"""The tests of the V&V side's Python packages and of the campaign machinery (CTest runs them: tests/CMakeLists.txt)."""
