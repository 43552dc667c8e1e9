#include "io/write_gcode.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/convex_hull.hpp"
#include "io/atomic_file.hpp"
#include "io/encode_png.hpp"
#include "io/gcode_macro.hpp"

namespace mlslice {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

GcodeFlavor parse_gcode_flavor(const std::string& name) {
  if (name == "marlin") return GcodeFlavor::Marlin;
  if (name == "marlin2") return GcodeFlavor::Marlin2;
  if (name == "reprap" || name == "reprapfirmware") return GcodeFlavor::RepRap;
  if (name == "klipper") return GcodeFlavor::Klipper;
  throw std::invalid_argument("unknown G-code flavor '" + name + "', expected marlin, marlin2, reprap or klipper");
}

const char* to_string(GcodeFlavor f) {
  switch (f) {
    case GcodeFlavor::Marlin:
      return "marlin";
    case GcodeFlavor::Marlin2:
      return "marlin2";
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
  std::string out = expand_macros(text, values);
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out;
}

double extrusion_per_mm(double width, double height, double filament_diameter, double multiplier) {
  const double bead = height * (width - height * (1.0 - kPi / 4.0));
  return bead * multiplier / (kPi * filament_diameter * filament_diameter / 4.0);
}

double path_extrusion_per_mm(const ExtrusionPath& path, double height, double filament_diameter, double multiplier) {
  const double flow = path.flow_ratio * multiplier;
  if (!path.round_bead) return extrusion_per_mm(path.width, height, filament_diameter, flow);
  const double bead = kPi * path.width * path.width / 4.0;
  return bead * flow / (kPi * filament_diameter * filament_diameter / 4.0);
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
    case PathRole::OverhangPerimeter:  // PrusaSlicer's: overhangs at the bridge speed
    case PathRole::BridgeInfill:
      return g.bridge_speed;
  }
  return g.perimeter_speed;
}

// One line of the program: a command or comment as it is, or a move whose feed rate the
// cooling may still lower (written once the times are known).
struct Line {
  std::string text;  // a command or comment, without its newline; empty for a move
  bool move = false;
  Eigen::Vector3d to{0, 0, 0};
  bool has_xy = false, has_z = false;
  double de = 0.0;    // filament, mm
  double feed = 0.0;  // mm/s
  bool extrusion = false;  // slowed by the cooling
  bool reset_e = false;    // G92 E0 (absolute E restarts)
  bool progress = false;   // M73 P<percent> R<minutes left>, from the times before it
  bool fan = false;        // where the layer's fan command goes, once its time is known (text: "" for none)
  // A fan line where a run of bridge paths starts (+1: the bridge fan) or ends (-1: back to
  // the layer's fan); 0: the layer's own fan line.
  int bridge_fan = 0;
  // An M204 line: the print and travel accelerations it sets, mm/s² (0: left as they are).
  double print_acceleration = 0, travel_acceleration = 0;
};

// Lays the print out as lines: travels with retraction and lift, extrusions, layer
// changes; tracks the nozzle and the filament pushed.
class Planner {
 public:
  explicit Planner(const GcodeSettings& g) : g_(g) {}

  void text(std::string t) {
    Line l;
    l.text = std::move(t);
    lines_.push_back(std::move(l));
  }
  void progress() {
    Line l;
    l.progress = true;
    lines_.push_back(l);
  }

  void travel(const Eigen::Vector2d& to, bool leaves_part) {
    const double len = (to - pos_).norm();
    if (len < 1e-9) return;
    const bool retract = leaves_part && len > g_.retract_before_travel && g_.retract_length > 0;
    if (retract) filament_move(-g_.retract_length);
    const bool lift = retract && g_.retract_lift > 0;
    if (lift) z_move(z_ + g_.retract_lift);
    Line l;
    l.move = l.has_xy = true;
    l.to = {to.x(), to.y(), z_};
    l.feed = g_.travel_speed;
    lines_.push_back(l);
    pos_ = to;
    if (lift) z_move(z_);
    if (retract) filament_move(g_.retract_length);
  }

  // `slowable`: the cooling may slow it down (not a bridge).
  void extrude_to(const Eigen::Vector2d& to, double e_per_mm, double speed, bool slowable = true) {
    const double len = (to - pos_).norm();
    if (len < 1e-9) return;
    Line l;
    l.move = l.has_xy = true;
    l.extrusion = slowable;
    l.to = {to.x(), to.y(), z_};
    l.de = len * e_per_mm;
    l.feed = speed;
    filament_ += l.de;
    lines_.push_back(l);
    pos_ = to;
  }

  void layer_z(double z) {
    z_ = z;
    z_move(z);
    if (!g_.relative_e) {
      Line l;
      l.text = "G92 E0";
      l.reset_e = true;
      lines_.push_back(l);
    }
  }

  // A fan line filled in once the layer's time is known (bridge: +1 start, -1 end of bridges).
  void fan_line(int bridge) {
    Line l;
    l.fan = true;
    l.bridge_fan = bridge;
    lines_.push_back(l);
  }

  // M204 with `a` mm/s² (rounded as PrusaSlicer rounds) where it differs from the last one.
  void acceleration(double a) {
    const long v = static_cast<long>(std::floor(a + 0.5));
    if (v <= 0 || v == acceleration_) return;
    acceleration_ = v;
    const bool print_only = g_.flavor == GcodeFlavor::Marlin2 || g_.flavor == GcodeFlavor::RepRap;
    Line l;
    l.text = (print_only ? "M204 P" : "M204 S") + std::to_string(v);
    l.print_acceleration = static_cast<double>(v);
    l.travel_acceleration = print_only ? 0.0 : static_cast<double>(v);
    lines_.push_back(l);
  }

  void set_position(const Eigen::Vector2d& p) { pos_ = p; }
  double filament() const { return filament_; }
  std::vector<Line>& lines() { return lines_; }

 private:
  void z_move(double z) {
    Line l;
    l.move = l.has_z = true;
    l.to = {pos_.x(), pos_.y(), z};
    l.feed = g_.travel_speed;
    lines_.push_back(l);
  }
  void filament_move(double de) {
    Line l;
    l.move = true;
    l.to = {pos_.x(), pos_.y(), z_};
    l.de = de;
    l.feed = g_.retract_speed;
    lines_.push_back(l);
  }

  const GcodeSettings& g_;
  std::vector<Line> lines_;
  Eigen::Vector2d pos_{0, 0};
  double z_ = 0.0, filament_ = 0.0;
  long acceleration_ = 0;  // the last M204's, mm/s² (0: none yet)
};

// The accelerations the M204 lines so far have set, mm/s² (0: the machine's limits).
struct AccelerationsInForce {
  double print = 0, travel = 0;
};

// The moves of lines [begin, end) as the time model takes them, from `from`, with the
// accelerations in force (updated by the M204 lines among them).
std::vector<PlannedMove> planned_moves(const std::vector<Line>& lines, std::size_t begin, std::size_t end,
                                       Eigen::Vector3d& from, AccelerationsInForce& in_force) {
  std::vector<PlannedMove> moves;
  for (std::size_t i = begin; i < end; ++i) {
    const Line& l = lines[i];
    if (l.print_acceleration > 0) in_force.print = l.print_acceleration;
    if (l.travel_acceleration > 0) in_force.travel = l.travel_acceleration;
    PlannedMove m;
    m.acceleration = in_force.print, m.travel_acceleration = in_force.travel;
    if (l.move) {
      m.dx = l.to.x() - from.x(), m.dy = l.to.y() - from.y(), m.dz = l.to.z() - from.z();
      m.de = l.de;
      m.feedrate = l.feed;
      from = l.to;
    }
    moves.push_back(m);  // a text line is a move of zero length: no time, no junction break
  }
  return moves;
}

// Cooling and times: each layer [bounds[k], bounds[k+1]) is slowed down if it is too
// fast; returns every line's time (s) and counts the slowed layers.
std::vector<double> time_lines(std::vector<Line>& lines, const std::vector<std::size_t>& bounds,
                               const GcodeSettings& g, const Eigen::Vector3d& start, std::size_t& slowed) {
  Eigen::Vector3d from = start;  // where the start template is taken to leave the nozzle
  AccelerationsInForce in_force;  // (the templates' own M204s are not read: they are not timed)
  std::vector<PlannedMove> all = planned_moves(lines, 0, bounds.front(), from, in_force);
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    std::vector<PlannedMove> layer = planned_moves(lines, bounds[k], bounds[k + 1], from, in_force);
    std::vector<bool> extrusion(layer.size());
    for (std::size_t i = 0; i < layer.size(); ++i) extrusion[i] = lines[bounds[k] + i].extrusion;
    const std::vector<PlannedMove> before = layer;
    slow_down_layer(layer, extrusion, g.cooling, g.limits);
    bool any = false;
    for (std::size_t i = 0; i < layer.size(); ++i) {
      lines[bounds[k] + i].feed = layer[i].feedrate;
      any |= layer[i].feedrate != before[i].feedrate;
    }
    slowed += any;
    all.insert(all.end(), layer.begin(), layer.end());
  }
  const std::vector<PlannedMove> tail = planned_moves(lines, bounds.back(), lines.size(), from, in_force);
  all.insert(all.end(), tail.begin(), tail.end());
  return estimate_move_times(all, g.limits);  // the whole print planned at once: junctions between layers too
}

// Standard base64 (RFC 4648) of PNG bytes.
std::string base64(const std::string& bytes) {
  static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<std::uint8_t>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// The characters a thumbnail line carries after "; " (PrusaSlicer's width).
constexpr std::size_t kBase64Line = 78;

void write_thumbnails(std::ostream& out, const std::vector<RgbaImage>& thumbnails) {
  for (const RgbaImage& t : thumbnails) {
    std::ostringstream png;
    encode_png(png, t.pixels, t.width, t.height, "thumbnail", PngColour::Rgba);
    const std::string text = base64(png.str());
    out << "\n;\n; thumbnail begin " << t.width << "x" << t.height << " " << text.size() << "\n";
    for (std::size_t i = 0; i < text.size(); i += kBase64Line) out << "; " << text.substr(i, kBase64Line) << "\n";
    out << "; thumbnail end\n;\n";
  }
  if (!thumbnails.empty()) out << "\n";
}

}  // namespace

GcodeSummary write_gcode_file(const std::string& path, const std::vector<PrintLayer>& layers,
                              const GcodeSettings& settings) {
  AtomicFile file(path);
  const GcodeSummary s = write_gcode(file.stream(), layers, settings);
  file.commit();
  return s;
}

namespace {

// Klipper's object definitions: each object's name, the centre of its outline's bounding
// box and its outline (the convex hull of every path point it has), in the header.
void write_object_definitions(std::ostream& out, const std::vector<PrintLayer>& layers, const GcodeSettings& g) {
  std::vector<std::vector<Eigen::Vector2d>> points(g.object_names.size());
  for (const PrintLayer& l : layers)
    for (const ExtrusionPath& p : l.paths)
      if (p.object >= 0 && static_cast<std::size_t>(p.object) < points.size())
        points[p.object].insert(points[p.object].end(), p.points.begin(), p.points.end());
  for (std::size_t o = 0; o < points.size(); ++o) {
    const std::vector<Eigen::Vector2d> hull = convex_hull(points[o]);
    if (hull.empty()) continue;
    Eigen::Vector2d lo = hull.front(), hi = hull.front();
    for (const auto& q : hull) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    out << "EXCLUDE_OBJECT_DEFINE NAME=" << g.object_names[o] << " CENTER=" << num(0.5 * (lo.x() + hi.x()), 3) << ","
        << num(0.5 * (lo.y() + hi.y()), 3) << " POLYGON=[";
    for (std::size_t i = 0; i < hull.size(); ++i)
      out << (i ? "," : "") << "[" << num(hull[i].x(), 3) << "," << num(hull[i].y(), 3) << "]";
    out << "]\n";
  }
}

void open_object(Planner& p, const GcodeSettings& g, int object) {
  const std::string& name = g.object_names[object];
  if (g.flavor == GcodeFlavor::Klipper) {
    p.text("EXCLUDE_OBJECT_START NAME=" + name);
  } else {
    p.text("; printing object " + name);
    p.text("M486 S" + std::to_string(object));
  }
}

void close_object(Planner& p, const GcodeSettings& g, int object) {
  const std::string& name = g.object_names[object];
  if (g.flavor == GcodeFlavor::Klipper) {
    p.text("EXCLUDE_OBJECT_END NAME=" + name);
  } else {
    p.text("; stop printing object " + name);
    p.text("M486 S-1");
  }
}

// The height of a path's bead: a round thread (a thick bridge) is as tall as it is wide,
// every other bead is the layer's height (PrusaSlicer's bridging flow: height = diameter).
double path_height(const ExtrusionPath& path, double layer_height) {
  return path.round_bead ? path.width : layer_height;
}

// What separates two heights in `;HEIGHT:`: PrusaSlicer writes the tag where the path's
// height changes by more than its EPSILON.
constexpr double kHeightTolerance = 1e-4;  // mm

// Bridge infill and overhang perimeters (PrusaSlicer's is_bridge): the bridge speed and
// fan, never slowed by the cooling.
bool is_bridge(PathRole role) { return role == PathRole::BridgeInfill || role == PathRole::OverhangPerimeter; }

// A path's acceleration in PrusaSlicer 2.5's order (GCode::_extrude): the first layer's,
// the perimeters' (overhangs too), the bridges', the infill's (solid, top and bridges too),
// each where not 0, else the default (the skirt's too). mm/s².
double path_acceleration(PathRole role, bool first_layer, const GcodeSettings& g) {
  const bool perimeter =
      role == PathRole::ExternalPerimeter || role == PathRole::Perimeter || role == PathRole::OverhangPerimeter;
  const bool bridge = is_bridge(role);
  const bool infill = role == PathRole::BridgeInfill || role == PathRole::InternalInfill ||
                      role == PathRole::SolidInfill || role == PathRole::TopSolidInfill;
  if (first_layer && g.first_layer_acceleration > 0) return g.first_layer_acceleration;
  if (perimeter && g.perimeter_acceleration > 0) return g.perimeter_acceleration;
  if (bridge && g.bridge_acceleration > 0) return g.bridge_acceleration;
  if (infill && g.infill_acceleration > 0) return g.infill_acceleration;
  return g.default_acceleration;
}

// A template's lines as text lines of the program.
void template_lines(Planner& p, const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) p.text(line);
}

// The layers' paths as program lines; returns where each layer starts (and, last, where
// the lines after the layers start).
std::vector<std::size_t> plan_layers(Planner& p, const std::vector<PrintLayer>& layers, const GcodeSettings& g,
                                     const std::vector<std::pair<std::string, std::string>>& values) {
  std::vector<std::size_t> bounds;
  const bool labels = g.label_objects && !g.object_names.empty();
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const PrintLayer& l = layers[k];
    bounds.push_back(p.lines().size());
    p.text(";LAYER_CHANGE");
    p.text(";Z:" + num(l.z, 3));
    p.text(";HEIGHT:" + num(l.height, 3));
    if (g.flavor == GcodeFlavor::Klipper) p.text("SET_PRINT_STATS_INFO CURRENT_LAYER=" + std::to_string(k + 1));
    p.progress();
    if (!g.before_layer_gcode.empty())
      template_lines(p, expand_template(g.before_layer_gcode, layer_template_values(values, k, l.z)));
    p.layer_z(l.z);
    if (!g.layer_gcode.empty())
      template_lines(p, expand_template(g.layer_gcode, layer_template_values(values, k, l.z)));
    p.fan_line(0);
    int object = -1;
    bool bridging = false;  // inside a run of bridge paths (the bridge fan on)
    double height = l.height;  // the last ;HEIGHT: written
    for (const ExtrusionPath& path : l.paths) {
      if (path.points.size() < 2) continue;
      const bool bridge = is_bridge(path.role);
      const int next = labels && path.object >= 0 && static_cast<std::size_t>(path.object) < g.object_names.size()
                           ? path.object
                           : -1;
      // A run of bridges ends inside its object's block (a host may skip the block).
      if (bridging && (!bridge || next != object)) p.fan_line(-1), bridging = false;
      if (next != object) {
        if (object >= 0) close_object(p, g, object);
        if (next >= 0) open_object(p, g, next);
        object = next;
      }
      p.text(";TYPE:" + std::string(to_string(path.role)));
      p.text(";WIDTH:" + num(path.width, 3));
      // A viewer reads each path's height from the last ;HEIGHT: (a thick bridge's thread
      // is taller than the layer): written where it changes, and back after it.
      if (std::abs(path_height(path, l.height) - height) > kHeightTolerance) {
        height = path_height(path, l.height);
        p.text(";HEIGHT:" + num(height, 3));
      }
      const double epm = path_extrusion_per_mm(path, l.height, g.filament_diameter, g.extrusion_multiplier);
      const double role = role_speed(path.role, g);
      // PrusaSlicer's first_layer_speed: in mm/s every first-layer extrusion's, whatever its
      // role; as a percentage a fraction of each role's.
      const double speed = k != 0                             ? role
                           : g.first_layer_speed_fraction > 0 ? g.first_layer_speed_fraction * role
                                                              : g.first_layer_speed;
      p.travel(path.points.front(), path.travel_leaves_part);
      // PrusaSlicer sets the feature's acceleration after the travel and the default again
      // after the path (Planner::acceleration writes only changes; 0 writes nothing).
      if (g.default_acceleration > 0) p.acceleration(path_acceleration(path.role, k == 0, g));
      // The bridge fan from the first bridge path's start (after the travel, as PrusaSlicer).
      if (bridge && !bridging) p.fan_line(+1);
      bridging = bridge;
      for (std::size_t i = 1; i < path.points.size(); ++i) p.extrude_to(path.points[i], epm, speed, !bridge);
      if (path.closed) p.extrude_to(path.points.front(), epm, speed, !bridge);
      p.acceleration(g.default_acceleration);
    }
    if (bridging) p.fan_line(-1);
    if (object >= 0) close_object(p, g, object);
  }
  bounds.push_back(p.lines().size());
  return bounds;
}

// M73 P<percent done> R<minutes left> from `done` of `total` seconds (PrusaSlicer's rounding).
std::string progress_line(double done, double total) {
  const int percent = total > 0 ? static_cast<int>(std::floor(100.0 * done / total)) : 100;
  const int minutes = static_cast<int>((std::max(0.0, total - done) + 0.5) / 60.0);
  return "M73 P" + std::to_string(std::clamp(percent, 0, 100)) + " R" + std::to_string(minutes);
}

// M106 S<0-255> ; <what> <percent> %, or M107 for off.
std::string fan_command(int percent, const char* what) {
  return percent > 0 ? "M106 S" + std::to_string(std::lround(255.0 * percent / 100.0)) + " ; " + what + " " +
                           std::to_string(percent) + " %"
                     : std::string("M107 ; ") + what + " off";
}

// Each layer's fan command (io/gcode_fan.hpp) from its time after the slow-down, where the
// speed changes; around each run of bridges the bridge fan and back, where it is faster.
void set_fan_lines(std::vector<Line>& lines, const std::vector<std::size_t>& bounds, const std::vector<double>& times,
                   const GcodeSettings& g) {
  int current = 0;  // off from the header on
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    double layer_time = 0.0;
    for (std::size_t i = bounds[k]; i < bounds[k + 1]; ++i) layer_time += times[i];
    const int speed = layer_fan_speed(g.fan, g.cooling, k, layer_time);
    const int bridge = bridge_fan_speed(g.fan, k, speed);
    bool layer_line = speed != current;  // the layer's own fan line still to fill
    current = speed;
    for (std::size_t i = bounds[k]; i < bounds[k + 1]; ++i) {
      Line& l = lines[i];
      if (!l.fan) continue;
      if (l.bridge_fan == 0 && layer_line) l.text = fan_command(speed, "fan"), layer_line = false;
      if (l.bridge_fan != 0 && bridge != speed)
        l.text = l.bridge_fan > 0 ? fan_command(bridge, "bridge fan") : fan_command(speed, "fan");
    }
  }
}

// Writes the lines: moves with their feed rates (F only where it changes), E absolute or
// relative, progress from the times.
void write_lines(std::ostream& out, const std::vector<Line>& lines, const std::vector<double>& times, double total,
                 const GcodeSettings& g) {
  double done = 0.0, e = 0.0, f = -1.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (l.progress) {
      out << progress_line(done, total) << "\n";
    } else if (l.fan) {
      if (!l.text.empty()) out << l.text << "\n";
    } else if (!l.move) {
      if (l.reset_e) e = 0.0;
      out << l.text << "\n";
    } else {
      out << "G1";
      if (l.has_xy) out << " X" << num(l.to.x(), 3) << " Y" << num(l.to.y(), 3);
      if (l.has_z) out << " Z" << num(l.to.z(), 3);
      if (l.de != 0.0) {
        e += l.de;
        out << " E" << num(g.relative_e ? l.de : e, 5);
      }
      if (l.feed * 60.0 != f) {
        f = l.feed * 60.0;
        out << " F" << num(f, 0);
      }
      out << "\n";
    }
    done += times[i];
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> template_values(const GcodeSettings& g, std::size_t layer_count,
                                                                 double max_layer_z) {
  const double prime_e = 57.0 * extrusion_per_mm(1.5 * g.nozzle_diameter, g.first_layer_height, g.filament_diameter,
                                                 g.extrusion_multiplier);
  std::vector<std::pair<std::string, std::string>> values = {
      {"temperature", num(g.temperature, 1)},
      {"first_layer_temperature", num(g.temperature, 1)},  // one temperature for the print
      {"bed_temperature", num(g.bed_temperature, 1)},
      {"first_layer_bed_temperature", num(g.bed_temperature, 1)},
      {"first_layer_height", num(g.first_layer_height, 3)},
      {"layer_height", num(g.layer_height, 3)},
      {"nozzle_diameter", num(g.nozzle_diameter, 3)},
      {"filament_diameter", num(g.filament_diameter, 3)},
      {"bed_x", num(g.bed_x, 3)},
      {"bed_y", num(g.bed_y, 3)},
      {"total_layer_count", std::to_string(layer_count)},
      {"prime_e", num(prime_e, 5)},
  };
  values.insert(values.end(), g.profile_values.begin(), g.profile_values.end());  // after mlslice's: those win
  // PrusaSlicer's placeholders of the print itself (one extruder, no wipe tower), and its
  // defaults of the keys its profiles' templates use, where no profile gave them.
  const std::vector<std::pair<std::string, std::string>> print = {
      {"max_layer_z", num(max_layer_z, 3)}, {"initial_tool", "0"},  {"initial_extruder", "0"},
      {"current_extruder", "0"},           {"has_wipe_tower", "0"}, {"has_single_extruder_multi_material_priming", "0"},
      {"z_offset", "0"},                    {"max_print_height", "200"}};
  values.insert(values.end(), print.begin(), print.end());
  return values;
}

std::vector<std::pair<std::string, std::string>> layer_template_values(
    const std::vector<std::pair<std::string, std::string>>& values, std::size_t layer, double z) {
  std::vector<std::pair<std::string, std::string>> v = {{"layer_num", std::to_string(layer)}, {"layer_z", num(z, 3)}};
  v.insert(v.end(), values.begin(), values.end());
  return v;
}

GcodeSummary write_gcode(std::ostream& out, const std::vector<PrintLayer>& layers, const GcodeSettings& g) {
  const auto values = template_values(g, layers.size(), layers.empty() ? 0.0 : layers.back().z);
  const std::string start = expand_template(g.start_gcode.empty() ? kDefaultStartGcode : g.start_gcode, values);
  const std::string end = expand_template(g.end_gcode.empty() ? kDefaultEndGcode : g.end_gcode, values);

  // The program first (the times decide the cooling and the progress), then the file.
  Planner p(g);
  template_lines(p, start);
  p.text(g.relative_e ? "M83" : "M82");  // the template may have switched E mode (PrusaSlicer's MK3S one does)
  p.text("G92 E0");
  const Eigen::Vector2d nozzle(100.0, 3.0);  // where the default start template leaves the nozzle
  p.set_position(nozzle);
  const std::vector<std::size_t> bounds = plan_layers(p, layers, g, values);
  p.progress();
  template_lines(p, end);
  GcodeSummary sum;
  std::vector<Line>& lines = p.lines();
  const std::vector<double> times =
      time_lines(lines, bounds, g, Eigen::Vector3d(nozzle.x(), nozzle.y(), g.first_layer_height), sum.slowed_layers);
  for (double t : times) sum.time_s += t;
  set_fan_lines(lines, bounds, times, g);

  out << "; generated by mlslice " << g.version << "\n";
  write_thumbnails(out, g.thumbnails);
  out << "; flavor: " << to_string(g.flavor) << "\n";
  out << "; extrusion model: rounded rectangle (PrusaSlicer), A = h * (w - h * (1 - pi/4)); thick bridges and "
         "overhang perimeters a round thread, A = pi * w^2 / 4\n";
  out << "; time estimate: PrusaSlicer's planner model (acceleration, jerk), start and end templates not timed\n";
  for (const auto& [k, v] : g.settings) out << "; " << k << " = " << v << "\n";
  out << "G21 ; millimetres\nG90 ; absolute XYZ\n" << (g.relative_e ? "M83 ; relative E\n" : "M82 ; absolute E\n");
  out << "G92 E0\n";
  if (g.flavor == GcodeFlavor::Klipper) out << "SET_PRINT_STATS_INFO TOTAL_LAYER=" << layers.size() << "\n";
  if (g.label_objects && !g.object_names.empty()) {
    if (g.flavor == GcodeFlavor::Klipper)
      write_object_definitions(out, layers, g);
    else
      out << "M486 T" << g.object_names.size() << "\n";
  }
  out << progress_line(0.0, sum.time_s) << "\n";
  if (g.fan.enabled) out << "M107 ; fan off for the first layer\n";
  write_lines(out, lines, times, sum.time_s, g);

  sum.layers = layers.size();
  sum.filament_mm = p.filament();
  sum.filament_cm3 = p.filament() * kPi * g.filament_diameter * g.filament_diameter / 4.0 / 1000.0;
  out << "; filament used [mm] = " << num(sum.filament_mm, 2) << "\n";
  out << "; filament used [cm3] = " << num(sum.filament_cm3, 2) << "\n";
  out << "; estimated printing time (normal mode) = " << format_duration(sum.time_s) << "\n";
  return sum;
}

MachineLimits prusaslicer_default_limits() {
  MachineLimits m;
  m.max_feedrate_x = m.max_feedrate_y = 500, m.max_feedrate_z = 12, m.max_feedrate_e = 120;
  m.max_acceleration_x = m.max_acceleration_y = 9000, m.max_acceleration_z = 500, m.max_acceleration_e = 10000;
  m.max_acceleration_extruding = m.max_acceleration_retracting = m.max_acceleration_travel = 1500;
  m.max_jerk_x = m.max_jerk_y = 10, m.max_jerk_z = 0.2, m.max_jerk_e = 2.5;
  m.min_extruding_rate = m.min_travel_rate = 0;
  return m;
}

}  // namespace mlslice
