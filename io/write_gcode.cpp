#include "io/write_gcode.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace mlslice {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

GcodeFlavor parse_gcode_flavor(const std::string& name) {
  if (name == "marlin" || name == "marlin2") return GcodeFlavor::Marlin;
  if (name == "reprap" || name == "reprapfirmware") return GcodeFlavor::RepRap;
  if (name == "klipper") return GcodeFlavor::Klipper;
  throw std::invalid_argument("unknown G-code flavor '" + name + "', expected marlin, reprap or klipper");
}

const char* to_string(GcodeFlavor f) {
  switch (f) {
    case GcodeFlavor::Marlin:
      return "marlin";
    case GcodeFlavor::RepRap:
      return "reprap";
    case GcodeFlavor::Klipper:
      return "klipper";
  }
  return "?";
}

const char* const kDefaultStartGcode =
    "M140 S{bed_temperature} ; set bed temperature\n"
    "M104 S{temperature} ; set hotend temperature\n"
    "G28 ; home all axes\n"
    "M190 S{bed_temperature} ; wait for bed temperature\n"
    "M109 S{temperature} ; wait for hotend temperature\n"
    "G1 Z5 F3000 ; lift\n"
    "G1 X3 Y3 F6000 ; to the prime line\n"
    "G1 Z{first_layer_height} F600\n"
    "G1 X60 Y3 E{prime_e} F900 ; prime line\n"
    "G1 X100 Y3 F6000 ; wipe\n";

const char* const kDefaultEndGcode =
    "M104 S0 ; hotend off\n"
    "M140 S0 ; bed off\n"
    "M107 ; fan off\n"
    "G91 ; relative positioning\n"
    "G1 Z10 F600 ; lift\n"
    "G90 ; absolute positioning\n"
    "G1 X0 Y{bed_y} F3000 ; present the print\n"
    "M84 ; motors off\n";

std::string expand_template(const std::string& text, const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '{') {
      out += text[i++];
      continue;
    }
    const std::size_t close = text.find('}', i);
    if (close == std::string::npos) throw std::invalid_argument("unclosed '{' in the G-code template");
    const std::string name = text.substr(i + 1, close - i - 1);
    bool found = false;
    for (const auto& [k, v] : values)
      if (k == name) {
        out += v;
        found = true;
        break;
      }
    if (!found) {
      std::string known;
      for (const auto& kv : values) known += (known.empty() ? "" : ", ") + kv.first;
      throw std::invalid_argument("unknown placeholder {" + name + "} in the G-code template; known: " + known);
    }
    i = close + 1;
  }
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out;
}

double extrusion_per_mm(double width, double height, double filament_diameter, double multiplier) {
  const double bead = height * (width - height * (1.0 - kPi / 4.0));
  return bead * multiplier / (kPi * filament_diameter * filament_diameter / 4.0);
}

std::string format_duration(double seconds) {
  long s = std::lround(seconds);
  const long d = s / 86400;
  s %= 86400;
  const long h = s / 3600, m = (s % 3600) / 60, r = s % 60;
  std::ostringstream o;
  if (d) o << d << "d ";
  if (d || h) o << h << "h ";
  if (d || h || m) o << m << "m ";
  o << r << "s";
  return o.str();
}

namespace {

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

double role_speed(PathRole r, const GcodeSettings& g) {
  switch (r) {
    case PathRole::ExternalPerimeter:
      return g.external_perimeter_speed;
    case PathRole::Perimeter:
    case PathRole::Skirt:
      return g.perimeter_speed;
    case PathRole::SolidInfill:
      return g.solid_infill_speed;
    case PathRole::TopSolidInfill:
      return g.top_solid_infill_speed;
    case PathRole::InternalInfill:
      return g.infill_speed;
  }
  return g.perimeter_speed;
}

// Tracks position, E and feed rate; writes moves and adds up time and filament.
class Writer {
 public:
  Writer(std::ostream& out, const GcodeSettings& g) : out_(out), g_(g) {}

  void feed(double mm_s) {
    const double f = mm_s * 60.0;
    if (f != f_) {
      out_ << " F" << num(f, 0);
      f_ = f;
    }
  }

  void travel(const Eigen::Vector2d& to, bool leaves_part) {
    const double len = (to - pos_).norm();
    if (len < 1e-9) return;
    const bool retract = leaves_part && len > g_.retract_before_travel && g_.retract_length > 0;
    if (retract) retract_filament();
    const bool lift = retract && g_.retract_lift > 0;
    if (lift) move_z(z_ + g_.retract_lift, g_.travel_speed);
    out_ << "G1 X" << num(to.x(), 3) << " Y" << num(to.y(), 3);
    feed(g_.travel_speed);
    out_ << "\n";
    time_ += len / g_.travel_speed;
    pos_ = to;
    if (lift) move_z(z_, g_.travel_speed);
    if (retract) unretract();
  }

  void extrude_to(const Eigen::Vector2d& to, double e_per_mm, double speed) {
    const double len = (to - pos_).norm();
    if (len < 1e-9) return;
    const double de = len * e_per_mm;
    e_ += de;
    filament_ += de;
    out_ << "G1 X" << num(to.x(), 3) << " Y" << num(to.y(), 3) << " E" << num(g_.relative_e ? de : e_, 5);
    feed(speed);
    out_ << "\n";
    time_ += len / speed;
    pos_ = to;
  }

  void layer_z(double z) {
    z_ = z;
    move_z(z, g_.travel_speed);
    if (!g_.relative_e) {
      out_ << "G92 E0\n";
      e_ = 0.0;
    }
  }

  double filament() const { return filament_; }
  double time() const { return time_; }
  void set_position(const Eigen::Vector2d& p) { pos_ = p; }

 private:
  void move_z(double z, double speed) {
    out_ << "G1 Z" << num(z, 3);
    feed(speed);
    out_ << "\n";
  }
  void retract_filament() {
    e_ -= g_.retract_length;
    out_ << "G1 E" << num(g_.relative_e ? -g_.retract_length : e_, 5);
    feed(g_.retract_speed);
    out_ << "\n";
    time_ += g_.retract_length / g_.retract_speed;
  }
  void unretract() {
    e_ += g_.retract_length;
    out_ << "G1 E" << num(g_.relative_e ? g_.retract_length : e_, 5);
    feed(g_.retract_speed);
    out_ << "\n";
    time_ += g_.retract_length / g_.retract_speed;
  }

  std::ostream& out_;
  const GcodeSettings& g_;
  Eigen::Vector2d pos_{0, 0};
  double z_ = 0.0, e_ = 0.0, f_ = -1.0, filament_ = 0.0, time_ = 0.0;
};

}  // namespace

GcodeSummary write_gcode(std::ostream& out, const std::vector<PrintLayer>& layers, const GcodeSettings& g) {
  const double prime_e = 57.0 * extrusion_per_mm(1.5 * g.nozzle_diameter, g.first_layer_height, g.filament_diameter,
                                                 g.extrusion_multiplier);
  const std::vector<std::pair<std::string, std::string>> values = {
      {"temperature", num(g.temperature, 1)},
      {"bed_temperature", num(g.bed_temperature, 1)},
      {"first_layer_height", num(g.first_layer_height, 3)},
      {"layer_height", num(g.layer_height, 3)},
      {"nozzle_diameter", num(g.nozzle_diameter, 3)},
      {"filament_diameter", num(g.filament_diameter, 3)},
      {"bed_x", num(g.bed_x, 3)},
      {"bed_y", num(g.bed_y, 3)},
      {"total_layer_count", std::to_string(layers.size())},
      {"prime_e", num(prime_e, 5)},
  };
  const std::string start = expand_template(g.start_gcode.empty() ? kDefaultStartGcode : g.start_gcode, values);
  const std::string end = expand_template(g.end_gcode.empty() ? kDefaultEndGcode : g.end_gcode, values);

  out << "; generated by mlslice " << g.version << "\n";
  out << "; flavor: " << to_string(g.flavor) << "\n";
  out << "; extrusion model: rounded rectangle (PrusaSlicer), A = h * (w - h * (1 - pi/4))\n";
  out << "; time estimate: constant feed rates, acceleration ignored\n";
  for (const auto& [k, v] : g.settings) out << "; " << k << " = " << v << "\n";
  out << "G21 ; millimetres\nG90 ; absolute XYZ\n" << (g.relative_e ? "M83 ; relative E\n" : "M82 ; absolute E\n");
  out << "G92 E0\n";
  if (g.flavor == GcodeFlavor::Klipper) out << "SET_PRINT_STATS_INFO TOTAL_LAYER=" << layers.size() << "\n";
  if (g.fan_speed > 0) out << "M107 ; fan off for the first layer\n";
  out << start;
  if (g.relative_e) out << "M83\n";
  out << "G92 E0\n";

  Writer w(out, g);
  w.set_position({100.0, 3.0});  // where the default start template leaves the nozzle
  GcodeSummary sum;
  sum.filament_mm = 0.0;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const PrintLayer& l = layers[k];
    out << ";LAYER_CHANGE\n;Z:" << num(l.z, 3) << "\n;HEIGHT:" << num(l.height, 3) << "\n";
    if (g.flavor == GcodeFlavor::Klipper) out << "SET_PRINT_STATS_INFO CURRENT_LAYER=" << (k + 1) << "\n";
    if (g.flavor == GcodeFlavor::Marlin) out << "M73 P" << (100 * k / layers.size()) << "\n";  // progress
    w.layer_z(l.z);
    if (k == 1 && g.fan_speed > 0) out << "M106 S" << num(std::min(100.0, g.fan_speed) * 2.55, 0) << " ; fan on\n";
    for (const ExtrusionPath& p : l.paths) {
      if (p.points.size() < 2) continue;
      out << ";TYPE:" << to_string(p.role) << "\n;WIDTH:" << num(p.width, 3) << "\n";
      const double epm = extrusion_per_mm(p.width, l.height, g.filament_diameter, g.extrusion_multiplier);
      const double speed = k == 0 ? std::min(g.first_layer_speed, role_speed(p.role, g)) : role_speed(p.role, g);
      w.travel(p.points.front(), p.travel_leaves_part);
      for (std::size_t i = 1; i < p.points.size(); ++i) w.extrude_to(p.points[i], epm, speed);
      if (p.closed) w.extrude_to(p.points.front(), epm, speed);
    }
  }
  out << end;
  sum.layers = layers.size();
  sum.filament_mm = w.filament();
  sum.filament_cm3 = w.filament() * kPi * g.filament_diameter * g.filament_diameter / 4.0 / 1000.0;
  sum.time_s = w.time();
  out << "; filament used [mm] = " << num(sum.filament_mm, 2) << "\n";
  out << "; filament used [cm3] = " << num(sum.filament_cm3, 2) << "\n";
  out << "; estimated printing time (normal mode) = " << format_duration(sum.time_s) << "\n";
  return sum;
}

GcodeSummary write_gcode_file(const std::string& path, const std::vector<PrintLayer>& layers,
                              const GcodeSettings& settings) {
  AtomicFile file(path);
  const GcodeSummary s = write_gcode(file.stream(), layers, settings);
  file.commit();
  return s;
}

}  // namespace mlslice
