// libFuzzer target: the CommonRoad XML loader and the route search on what it loaded.
// Any exception other than the documented LoadError (loader) and runtime_error (route),
// and any sanitizer finding, is a defect.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtplan::commonroad;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  Scenario sc;
  try {
    sc = parse_scenario(xml, "fuzz.xml");
  } catch (const LoadError&) {
    return 0;
  }
  for (const PlanningProblem& pp : sc.problems) {
    try {
      (void)find_route(sc, pp);
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
