#include "sumo/sumo_traffic.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <libsumo/libsumo.h>

namespace rtplan::sumo {
namespace {

/// libsumo's one simulation per process is in use.
std::atomic<bool> g_live{false};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// SUMO's speed mode bits all off: the ego moves as told, SUMO checks nothing for it.
constexpr int kSpeedModeNone = 0;
/// Lane-change mode 0: SUMO changes no lane for the ego.
constexpr int kLaneChangeModeNone = 0;
/// moveToXY's keepRoute 2: placed anywhere on the network, off its route if need be.
constexpr int kPlaceFreely = 2;
/// moveToXY's keepRoute 1: placed on the nearest lane of its route.
constexpr int kOnItsRoute = 1;

}  // namespace

double heading_of_sumo_angle(double degrees) { return std::remainder((90.0 - degrees) * std::numbers::pi / 180.0, 2.0 * std::numbers::pi); }

double sumo_angle_of_heading(double theta) {
  const double deg = 90.0 - theta * 180.0 / std::numbers::pi;
  return deg - 360.0 * std::floor(deg / 360.0);
}

SumoTraffic::SumoTraffic(const InteractiveScenario& sc) {
  if (g_live.exchange(true)) throw SumoError("libsumo runs one simulation per process and one is running");
  std::vector<std::string> args{"-c", sc.sumo_config, "--step-length", number(sc.dt), "--seed", std::to_string(sc.seed),
                                "--no-step-log", "true", "--no-warnings", "true", "--verbose", "false",
                                // The files name schemas on sumo.dlr.de: no lookup, offline.
                                "--xml-validation", "never", "--xml-validation.net", "never", "--xml-validation.routes", "never"};
  if (sc.lateral_resolution) args.insert(args.end(), {"--lateral-resolution", number(*sc.lateral_resolution)});
  try {
    libsumo::Simulation::load(args);
    for (int i = 0; i < sc.presimulation_steps; ++i) libsumo::Simulation::step();
  } catch (const std::exception& e) {
    g_live = false;
    throw SumoError(sc.sumo_config + ": SUMO: " + e.what());
  }
  // The ego's id must not be a vehicle of the route file.
  const std::vector<std::string> loaded = libsumo::Simulation::getLoadedIDList();
  while (std::find(loaded.begin(), loaded.end(), ego_id_) != loaded.end()) ego_id_ += "_";
}

SumoTraffic::~SumoTraffic() {
  try {
    libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Closing a simulation that failed: nothing left to release.
  }
  g_live = false;
}

void SumoTraffic::add_ego(const EgoPose& pose, double length, double width) {
  ego_length_ = length;
  ego_width_ = width;
  insert_ego(pose);
}

void SumoTraffic::insert_ego(const EgoPose& pose) {
  try {
    // A route of the edge under the ego: SUMO inserts a vehicle on a route; moveToXY then
    // places it freely.
    const libsumo::TraCIRoadPosition on = libsumo::Simulation::convertRoad(pose.x, pose.y);
    const std::string route = ego_id_ + "_route" + std::to_string(insertions_);
    libsumo::Route::add(route, {on.edgeID});
    libsumo::Vehicle::add(ego_id_, route, "DEFAULT_VEHTYPE", "now");
    libsumo::Vehicle::setLength(ego_id_, ego_length_);
    libsumo::Vehicle::setWidth(ego_id_, ego_width_);
    libsumo::Vehicle::setSpeedMode(ego_id_, kSpeedModeNone);
    libsumo::Vehicle::setLaneChangeMode(ego_id_, kLaneChangeModeNone);
  } catch (const std::exception& e) {
    throw SumoError(std::string("SUMO refused the ego: ") + e.what());
  }
  ++insertions_;
  ego_gone_ = false;
  place_ego(pose);
}

void SumoTraffic::move_ego(const EgoPose& pose) {
  if (ego_gone_) insert_ego(pose);
  else place_ego(pose);
}

void SumoTraffic::place_ego(const EgoPose& pose) {
  try {
    const double fx = pose.x + 0.5 * ego_length_ * std::cos(pose.theta), fy = pose.y + 0.5 * ego_length_ * std::sin(pose.theta);
    libsumo::Vehicle::moveToXY(ego_id_, "", -1, fx, fy, sumo_angle_of_heading(pose.theta), kPlaceFreely);
    libsumo::Vehicle::setSpeed(ego_id_, std::max(0.0, pose.v));
  } catch (const std::exception& e) {
    throw SumoError(std::string("SUMO could not place the ego: ") + e.what());
  }
}

void SumoTraffic::insert(const Insertion& v) {
  try {
    libsumo::Vehicle::add(v.id, v.route, v.type, "now", "first", "base", number(std::max(0.0, v.v)));
    const double fx = v.x + 0.5 * v.length * std::cos(v.theta), fy = v.y + 0.5 * v.length * std::sin(v.theta);
    libsumo::Vehicle::moveToXY(v.id, "", -1, fx, fy, sumo_angle_of_heading(v.theta), kOnItsRoute);
    if (v.hold) libsumo::Vehicle::setSpeed(v.id, 0.0);
  } catch (const std::exception& e) {
    throw SumoError("SUMO refused vehicle " + v.id + ": " + e.what());
  }
}

void SumoTraffic::remove(const std::string& id) {
  try {
    libsumo::Vehicle::remove(id);
  } catch (const std::exception& e) {
    throw SumoError("SUMO could not remove vehicle " + id + ": " + e.what());
  }
}

StepEvents SumoTraffic::step() {
  StepEvents ev;
  try {
    libsumo::Simulation::step();
    ev.teleported = libsumo::Simulation::getStartingTeleportIDList();
    ev.arrived = libsumo::Simulation::getArrivedIDList();
  } catch (const std::exception& e) {
    throw SumoError(std::string("SUMO step: ") + e.what());
  }
  // The ego's one-edge route ended under it: SUMO took it out; the next move puts it back.
  if (std::erase(ev.arrived, ego_id_) > 0) ego_gone_ = true;
  std::erase(ev.teleported, ego_id_);
  return ev;
}

std::vector<SumoVehicle> SumoTraffic::vehicles() const {
  std::vector<SumoVehicle> out;
  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    if (id == ego_id_) continue;
    SumoVehicle v;
    v.id = id;
    v.vehicle_class = libsumo::Vehicle::getVehicleClass(id);
    v.length = libsumo::Vehicle::getLength(id);
    v.width = libsumo::Vehicle::getWidth(id);
    const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(id);
    v.theta = heading_of_sumo_angle(libsumo::Vehicle::getAngle(id));
    v.x = front.x - 0.5 * v.length * std::cos(v.theta);
    v.y = front.y - 0.5 * v.length * std::sin(v.theta);
    v.v = libsumo::Vehicle::getSpeed(id);
    v.a = libsumo::Vehicle::getAcceleration(id);
    out.push_back(std::move(v));
  }
  return out;
}

double SumoTraffic::time() const { return libsumo::Simulation::getTime(); }

}  // namespace rtplan::sumo
