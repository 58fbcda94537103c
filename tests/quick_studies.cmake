# One line per study that has a quick size; see tests/CMakeLists.txt.
eulerlab_quick_study(stability)
eulerlab_quick_study(cost)
eulerlab_quick_study(tunnelling)
eulerlab_quick_study(restitution)
eulerlab_quick_study(tuning)
