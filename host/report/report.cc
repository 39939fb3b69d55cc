#include "host/report/report.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "host/model/export.h"
#include "host/object_files.h"
#include "host/report/svg_plot.h"
#include "host/run_folder.h"
#include "host/run_reader.h"

namespace tactus::host::report {

extern const char kViewerScript[];  // three.js and host/report/viewer.js (generated)

namespace {

// A CSV file by column name.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
};

std::string ReadCsv(const std::string& path, const std::vector<std::string>& need, Table& t) {
  std::ifstream in(path);
  if (!in) return "cannot open '" + path + "'";
  std::string line;
  if (!std::getline(in, line)) return path + ": empty";
  t.header = SplitCsvLine(line);
  for (const std::string& n : need) {
    if (t.Column(n) < 0) {
      std::string problem = path;
      problem += ":1: no column '";
      problem += n;
      problem += "'";
      return problem;
    }
  }
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (in.eof() && !line.empty()) break;  // a record cut by a crash (host/run_journal.h)
    if (line.empty()) continue;
    std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() != t.header.size()) {
      return path + ":" + std::to_string(number) + ": " + std::to_string(f.size()) +
             " fields, the header has " + std::to_string(t.header.size()) + " (truncated?)";
    }
    t.rows.push_back(std::move(f));
  }
  return "";
}

double Number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' ? v : std::nan("");
}

std::string ReadText(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open '" + path + "'";
  std::ostringstream o;
  o << in.rdbuf();
  text = o.str();
  return "";
}

const char* StateColour(const std::string& state) {
  static const std::map<std::string, const char*> colours = {
      {"idle", "#bdc3c7"},         {"transit", "#8e44ad"},     {"rezero", "#7f8c8d"},
      {"guarded_move", "#2980b9"}, {"press", "#16a085"},       {"follow", "#27ae60"},
      {"reacquire", "#f39c12"},    {"search", "#d35400"},      {"back_off", "#c0392b"},
      {"escape", "#e74c3c"},       {"top_move", "#3498db"},    {"top_press", "#1abc9c"},
      {"dwell", "#48c9b0"},        {"close_plane", "#6c3483"}, {"top_transit", "#a569bd"},
      {"top_rezero", "#95a5a6"},   {"retract", "#5b2c6f"},     {"await", "#7f8c8d"},
      {"done", "#2c3e50"}};
  const auto it = colours.find(state);
  return it == colours.end() ? "#95a5a6" : it->second;
}

std::string TopView(const Table& contours) {
  SvgPlot plot("Top view: the closed contour of each plane", "x (mm)", "y (mm)", 520, 520);
  plot.SetEqualAspect(true);
  const int c = contours.Column("contour"), x = contours.Column("x_mm"),
            y = contours.Column("y_mm");
  std::map<long, Series> by;
  for (const auto& row : contours.rows) {
    Series& s = by[std::lround(Number(row[static_cast<std::size_t>(c)]))];
    s.x.push_back(Number(row[static_cast<std::size_t>(x)]));
    s.y.push_back(Number(row[static_cast<std::size_t>(y)]));
  }
  const double n = static_cast<double>(std::max<std::size_t>(by.size(), 1));
  int k = 0;
  for (auto& [index, s] : by) {
    if (!s.x.empty()) {  // closed
      s.x.push_back(s.x.front());
      s.y.push_back(s.y.front());
    }
    // Low contours blue, high ones red.
    const double f = k++ / std::max(n - 1.0, 1.0);
    char colour[16];
    std::snprintf(colour, sizeof colour, "#%02x40%02x", static_cast<int>(40 + 200 * f),
                  static_cast<int>(240 - 200 * f));
    s.colour = colour;
    s.width = 1.0;
    plot.Add(std::move(s));
  }
  return plot.Render();
}

// The objects stand on the table at z = 0 (the run's place is a turn and a move in x, y), so
// object and world heights agree.
std::string RadiusProfile(const nlohmann::json& primitives, const sim::Shape* truth) {
  SvgPlot plot("Radius profile r(z): fitted circle per plane against the true object", "z (mm)",
               "radius (mm)");
  Series fitted{"fitted circles", "#c0392b", {}, {}, true, 3.0};
  if (primitives.contains("circles") && primitives["circles"].is_array()) {
    for (const auto& c : primitives["circles"]) {
      if (!c.contains("z") || !c.contains("radius") || !c["z"].is_number() ||
          !c["radius"].is_number())
        continue;
      fitted.x.push_back(c["z"].get<double>());
      fitted.y.push_back(c["radius"].get<double>());
    }
  }
  if (truth != nullptr) {
    const sim::Bounds b = truth->Box();
    Series line{"true object", "#2c3e50", {}, {}, false, 1.5};
    for (int i = 0; i <= 400; ++i) {
      const double z = b.lower.z() + (b.upper.z() - b.lower.z()) * i / 400.0;
      const double r = truth->SectionRadius(z);
      if (r < 0.0) continue;
      line.x.push_back(z * 1e3);
      line.y.push_back(r * 1e3);
    }
    if (!line.x.empty()) plot.Add(std::move(line));
  }
  plot.Add(std::move(fitted));
  return plot.Render();
}

std::string ForceState(const Table& log, const Table& events) {
  SvgPlot plot("Force and explorer state over time", "robot time (s)", "force (N)", 900, 320);
  const int t = log.Column("timestamp_s"), fx = log.Column("Fx_N"), fy = log.Column("Fy_N"),
            fz = log.Column("Fz_N");
  Series norm{"|F|", "#2c3e50", {}, {}, false, 1.0};
  std::vector<double> time(log.rows.size()), magnitude(log.rows.size());
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const auto& r = log.rows[i];
    const double x = Number(r[static_cast<std::size_t>(fx)]),
                 y = Number(r[static_cast<std::size_t>(fy)]),
                 z = Number(r[static_cast<std::size_t>(fz)]);
    time[i] = Number(r[static_cast<std::size_t>(t)]);
    magnitude[i] = std::sqrt(x * x + y * y + z * z);
  }
  // About 3,000 points drawn, each bin's lowest and highest: the largest force is drawn.
  MinMaxDecimate(time, magnitude, 1500, norm.x, norm.y);
  const int et = events.Column("timestamp_s"), es = events.Column("state");
  const double end = norm.x.empty() ? 0.0 : norm.x.back();
  for (std::size_t i = 0; i < events.rows.size(); ++i) {
    const std::string& state = events.rows[i][static_cast<std::size_t>(es)];
    const double a = Number(events.rows[i][static_cast<std::size_t>(et)]);
    const double b =
        i + 1 < events.rows.size() ? Number(events.rows[i + 1][static_cast<std::size_t>(et)]) : end;
    plot.AddBand({a, b, StateColour(state), state});
  }
  plot.Add(std::move(norm));
  return plot.Render();
}

std::string Row(const std::string& key, const std::string& value) {
  return "<tr><th>" + Escape(key) + "</th><td>" + Escape(value) + "</td></tr>\n";
}

std::string JsonTable(const nlohmann::json& j) {
  std::string out = "<table>\n";
  for (auto it = j.begin(); it != j.end(); ++it) out += Row(it.key(), it.value().dump());
  return out + "</table>\n";
}

}  // namespace

std::string WriteReport(const std::string& run_dir, const std::string& out_dir,
                        const std::string& truth_object, const std::string& model_dir) {
  const std::string dir = run_dir + "/";
  const std::string mdir = (model_dir.empty() ? run_dir : model_dir) + "/";
  std::string text;
  std::string problem = ReadText(dir + "summary.json", text);
  if (!problem.empty()) return problem;
  const nlohmann::json summary = nlohmann::json::parse(text, nullptr, false);
  if (summary.is_discarded() || !summary.is_object())
    return dir + "summary.json: not a JSON object (truncated?)";
  RunInfo info;
  problem = ParseRunSummary(text, dir + "summary.json", info);
  if (!problem.empty()) return problem;
  nlohmann::json metrics = nlohmann::json::object(), primitives = nlohmann::json::object();
  if (ReadText(mdir + "metrics.json", text).empty()) {
    metrics = nlohmann::json::parse(text, nullptr, false);
    if (metrics.is_discarded()) return mdir + "metrics.json: not JSON (truncated?)";
  }
  problem = ReadText(mdir + "primitives.json", text);
  if (!problem.empty()) return problem;
  primitives = nlohmann::json::parse(text, nullptr, false);
  if (primitives.is_discarded()) return mdir + "primitives.json: not JSON (truncated?)";
  Table contours, log, events;
  problem = ReadCsv(mdir + "contours.csv", {"contour", "x_mm", "y_mm", "z_mm"}, contours);
  if (problem.empty())
    problem = ReadCsv(dir + "log.csv", {"timestamp_s", "Fx_N", "Fy_N", "Fz_N"}, log);
  if (problem.empty()) problem = ReadCsv(dir + "events.csv", {"timestamp_s", "state"}, events);
  if (!problem.empty()) return problem;
  std::vector<model::SurfacePoint> points;
  problem = ReadContactsCsv(dir + "contacts.csv", points);
  if (!problem.empty()) return problem;
  model::TriMesh mesh;
  problem = model::ImportMesh(mdir + "model.ply", mesh);
  if (!problem.empty()) return problem;

  // The true profile, where the object is known and a solid of revolution.
  static ObjectStore objects;
  const sim::Shape* truth = nullptr;
  if (!ResolveObject(truth_object.empty() ? info.object : truth_object, objects, truth).empty()) {
    truth = nullptr;
  }
  const std::string top = TopView(contours);
  const std::string radius = RadiusProfile(primitives, truth);
  const std::string force = ForceState(log, events);

  std::ostringstream data;  // the 3-D view's input, mm
  data.precision(7);
  data << "{\"vertices\": [";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    data << (i ? "," : "") << v.x() << ',' << v.y() << ',' << v.z();
  }
  data << "], \"faces\": [";
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    data << (f ? "," : "") << mesh.faces[f][0] << ',' << mesh.faces[f][1] << ','
         << mesh.faces[f][2];
  }
  data << "], \"points\": [";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 p = points[i].point * 1e3;
    data << (i ? "," : "") << p.x() << ',' << p.y() << ',' << p.z();
  }
  data << "]}";

  std::ostringstream html;
  html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>tactus: "
       << Escape(info.object) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:24px;max-width:1000px;color:#222}\n"
       << "table{border-collapse:collapse;margin:8px 0 16px}th,td{border:1px solid #ccc;"
       << "padding:3px 8px;text-align:left;font-size:13px}th{background:#f4f4f4}\n"
       << "#view{width:960px;height:540px;border:1px solid #ccc;display:block}\n"
       << ".plots svg{margin:8px 8px 8px 0;border:1px solid #eee}\n</style></head><body>\n"
       << "<h1>tactus run: " << Escape(info.object) << "</h1>\n"
       << "<p>The object's model from touch alone: " << points.size() << " contacts, "
       << contours.rows.size() << " contour points, " << mesh.faces.size()
       << " triangles. Files beside this page: model.stl, model.obj, model.ply, model.glb, "
       << "run.mcap (Foxglove), contacts.csv, log.csv.</p>\n"
       << "<h2>3-D view</h2>\n<canvas id=\"view\"></canvas>\n"
       << "<p id=\"view-status\">3-D view: not drawn (the page's script did not run)</p>\n"
       << "<h2>Metrics against the true object</h2>\n"
       << (metrics.empty() ? std::string("<p>No metrics (no true object).</p>\n")
                           : JsonTable(metrics))
       << "<h2>Plots</h2>\n<div class=\"plots\">\n"
       << top << radius << force << "</div>\n<h2>Run summary</h2>\n"
       << JsonTable(summary) << "<script id=\"model-data\" type=\"application/json\">" << data.str()
       << "</script>\n"
       << "<script>" << kViewerScript << "</script>\n</body></html>\n";
  return WriteFilesAtomically(out_dir, {{"report.html", html.str()},
                                        {"top_view.svg", top},
                                        {"radius_profile.svg", radius},
                                        {"force_state.svg", force}});
}

}  // namespace tactus::host::report
