// The scene runner on the host: the reference output the Arm target must reproduce.
#include <cstdio>

#include "scene_runner.hpp"

int main() {
  const rtplan::embedded::Sink sink{[](const char* s) { std::printf("%s\n", s); }, nullptr};
  return rtplan::embedded::run_scenes(sink) == 0 ? 0 : 1;
}
