#include "validation/sumo_outputs.h"

#include <cmath>
#include <map>
#include <pugixml.hpp>
#include <stdexcept>

namespace sasim::validation {
namespace {

pugi::xml_node load_root(pugi::xml_document& doc, const std::filesystem::path& p, const char* root) {
  const pugi::xml_parse_result r = doc.load_file(p.c_str());
  if (!r) throw std::runtime_error(p.string() + ": " + r.description() + " at byte " + std::to_string(r.offset));
  const pugi::xml_node n = doc.child(root);
  if (!n) throw std::runtime_error(p.string() + ": no <" + std::string(root) + "> element");
  return n;
}

}  // namespace

std::vector<FcdRow> read_fcd(const std::filesystem::path& p) {
  pugi::xml_document doc;
  std::vector<FcdRow> out;
  for (const pugi::xml_node ts : load_root(doc, p, "fcd-export").children("timestep")) {
    const long k = std::lround(ts.attribute("time").as_double());
    for (const pugi::xml_node v : ts.children("vehicle"))
      out.push_back({k, v.attribute("id").as_string(), v.attribute("lane").as_string(), v.attribute("pos").as_double(),
                     v.attribute("speed").as_double()});
  }
  return out;
}

std::vector<SumoTrip> read_tripinfo(const std::filesystem::path& p) {
  pugi::xml_document doc;
  std::vector<SumoTrip> out;
  for (const pugi::xml_node x : load_root(doc, p, "tripinfos").children("tripinfo")) {
    SumoTrip t;
    t.id = x.attribute("id").as_string();
    t.depart_s = x.attribute("depart").as_double();
    t.depart_delay_s = x.attribute("departDelay").as_double();
    t.arrival_s = x.attribute("arrival").as_double(-1.0);
    t.duration_s = x.attribute("duration").as_double();
    t.waiting_time_s = x.attribute("waitingTime").as_double();
    t.waiting_count = x.attribute("waitingCount").as_int();
    t.time_loss_s = x.attribute("timeLoss").as_double();
    t.speed_factor = x.attribute("speedFactor").as_double(1.0);
    t.fuel_mg = x.child("emissions").attribute("fuel_abs").as_double();
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<TlsStateChange> read_tls_states(const std::filesystem::path& p) {
  pugi::xml_document doc;
  std::vector<TlsStateChange> out;
  std::map<std::string, std::string> last;
  for (const pugi::xml_node x : load_root(doc, p, "tlsStates").children("tlsState")) {
    TlsStateChange c{x.attribute("time").as_double(), x.attribute("id").as_string(), x.attribute("phase").as_int(),
                     x.attribute("state").as_string()};
    auto it = last.find(c.signal);
    if (it != last.end() && it->second == c.state) continue;
    last[c.signal] = c.state;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<TlsGreen> read_tls_switches(const std::filesystem::path& p) {
  pugi::xml_document doc;
  std::vector<TlsGreen> out;
  for (const pugi::xml_node x : load_root(doc, p, "tlsSwitches").children("tlsSwitch"))
    out.push_back({x.attribute("id").as_string(), x.attribute("fromLane").as_string(),
                   x.attribute("toLane").as_string(), x.attribute("begin").as_double(),
                   x.attribute("end").as_double()});
  return out;
}

std::vector<LoopCrossing> read_instant_loops(const std::filesystem::path& p) {
  pugi::xml_document doc;
  std::vector<LoopCrossing> out;
  for (const pugi::xml_node x : load_root(doc, p, "instantE1").children("instantOut")) {
    const std::string state = x.attribute("state").as_string();
    if (state != "enter" && state != "leave") continue;
    out.push_back({x.attribute("id").as_string(), x.attribute("vehID").as_string(), x.attribute("time").as_double(),
                   state == "enter"});
  }
  return out;
}

}  // namespace sasim::validation
