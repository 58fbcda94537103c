# One line per study that has a quick size; see tests/CMakeLists.txt.
