#include "render/run_picture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/number_format.h"
#include "render/svg_draw.h"

namespace hypark {

namespace {

using svg::Canvas;

constexpr double kTimeEps = 1e-6;  // logged times carry rounding (see RunSpan::contains)
constexpr const char* kExecuted = "#0b7a75";
constexpr const char* kVehicleFill = "#e8c3e0";
constexpr const char* kVehicleStroke = "#8e2c76";
constexpr double kLegendPx = 115.0;  // five legend lines below the scene

// ---- what is in force at a time ------------------------------------------------

// The last record at or before t_s (records are in time order), or null.
template <class Record>
const Record* lastAtOrBefore(const std::vector<Record>& records, double t_s) {
  const Record* found = nullptr;
  for (const Record& r : records)
    if (r.t_s <= t_s + kTimeEps) found = &r;
  return found;
}

const LoggedPlan* planAt(const RunRecord& run, double t_s) { return lastAtOrBefore(run.plans, t_s); }

// A plan log has no world record: its world is the plan's. Before the first
// world record (a take-over a step earlier) the first world stands in.
const WorldSpec& worldAt(const RunRecord& run, double t_s) {
  if (const LoggedWorld* w = lastAtOrBefore(run.worlds, t_s)) return w->world;
  if (!run.worlds.empty()) return run.worlds.front().world;
  if (const LoggedPlan* p = planAt(run, t_s)) return p->problem.world;
  if (!run.plans.empty()) return run.plans.front().problem.world;
  throw std::invalid_argument("the log holds neither a world nor a plan to render");
}

CarModel egoCar(const RunRecord& run) {
  if (run.take_over) return run.take_over->car;
  if (!run.plans.empty()) return run.plans.front().problem.car;
  return {};
}

// The maneuver's ends: the take-over's (a replan's problem starts where the ego stood).
std::pair<Pose2, Pose2> startGoal(const RunRecord& run) {
  if (run.take_over) return {run.take_over->start, run.take_over->goal};
  if (!run.plans.empty()) return {run.plans.front().problem.start, run.plans.front().problem.goal};
  return {};
}

// Where the ego stood after a step: hypark's command, SUMO's report once its
// driver has the ego back, nowhere once it has arrived.
std::optional<Pose2> egoPose(const RunStep& step) {
  if (step.arrived) return std::nullopt;
  return step.sumo_driven ? step.reported : step.commanded;
}

// The ego at t_s: the last step's pose, or the start before the first step.
// A plan log has no ego to show.
std::optional<Pose2> egoAt(const RunRecord& run, double t_s) {
  if (run.steps.empty()) return std::nullopt;
  if (const RunStep* s = lastAtOrBefore(run.steps, t_s)) return egoPose(*s);
  return startGoal(run).first;
}

std::string titleOf(const RunRecord& run, const RunPictureOptions& options) {
  if (!options.title.empty()) return options.title;
  if (run.header.scenario && !run.header.scenario->name.empty()) return run.header.scenario->name;
  if (!run.plans.empty() && !run.plans.front().problem.name.empty()) return run.plans.front().problem.name;
  return "run";
}

// ---- the view --------------------------------------------------------------------

Bounds unite(const Bounds& a, const Bounds& b) {
  if (!(b.width() > 0 && b.height() > 0)) return a;
  if (!(a.width() > 0 && a.height() > 0)) return b;
  return {std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
          std::max(a.max_y, b.max_y)};
}

// One view for every time of the run, so that frames line up: all worlds'
// bounds, grown to show start and goal, with room for the legend below.
struct View {
  Bounds scene;
  Canvas canvas;
};

// `b` grown to show `car` at `poses`, with the legend's room below.
View viewAround(const Bounds& b, const CarModel& car, const std::vector<Pose2>& poses, double pixels_per_m) {
  const Bounds scene = svg::fitFootprints(b, car, poses);
  Bounds frame = scene;
  frame.min_y -= kLegendPx / pixels_per_m;
  return {scene, Canvas(frame, pixels_per_m)};
}

View viewOf(const RunRecord& run, double pixels_per_m) {
  Bounds b;
  for (const LoggedWorld& w : run.worlds) b = unite(b, w.world.bounds);
  for (const LoggedPlan& p : run.plans) b = unite(b, p.problem.world.bounds);
  const auto [start, goal] = startGoal(run);
  return viewAround(b, egoCar(run), {start, goal}, pixels_per_m);
}

// ---- the executed path -------------------------------------------------------------

struct Executed {
  std::vector<Point2> hypark_driven;
  std::vector<Point2> sumo_driven;  ///< starts where hypark's part ends, so the line is unbroken
  std::vector<Pose2> trail;         ///< an ego pose every trail spacing
};

Executed executedUntil(const RunRecord& run, double t_s, double spacing_m) {
  Executed e;
  std::optional<Pose2> last_trail;
  for (const RunStep& s : run.steps) {
    if (s.t_s > t_s + kTimeEps) break;
    const std::optional<Pose2> p = egoPose(s);
    if (!p) continue;
    if (s.sumo_driven && e.sumo_driven.empty() && !e.hypark_driven.empty())
      e.sumo_driven.push_back(e.hypark_driven.back());
    (s.sumo_driven ? e.sumo_driven : e.hypark_driven).push_back({p->x, p->y});
    // A hair's tolerance: steps of 0.2 m should give an outline every 1 m, not every 1.2 m.
    if (!last_trail || distance(*last_trail, *p) >= spacing_m - 1e-9) {
      e.trail.push_back(*p);
      last_trail = p;
    }
  }
  return e;
}

// ---- drawing pieces ----------------------------------------------------------------

// An SVG id from a SUMO id, which may hold any character.
std::string idFrom(const std::string& prefix, const std::string& raw) {
  std::string id = prefix;
  for (const char c : raw) id += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return id;
}

Point2 centroid(const Footprint& fp) {
  Point2 c;
  for (const Point2& p : fp) c.x += p.x / 4, c.y += p.y / 4;
  return c;
}

// `suffix` keeps the ids unique when several plans are drawn (the animation).
void drawPlan(std::ostringstream& o, const Canvas& cv, const PlanResult& result, const std::string& suffix = "") {
  o << "<g id='input-paths" << suffix << "'>\n";
  svg::drawInputPaths(o, cv, result.input_paths);
  o << "</g>\n<g id='hybrid-path" << suffix << "'>\n";
  if (!result.path.empty()) {
    svg::drawGearPath(o, cv, result.path, 3.5);
    svg::drawCusps(o, cv, result.path);
  }
  o << "</g>\n";
}

void drawStartGoalGroup(std::ostringstream& o, const Canvas& cv, const RunRecord& run) {
  const auto [start, goal] = startGoal(run);
  o << "<g id='start-goal'>\n";
  svg::drawStartGoal(o, cv, egoCar(run), start, goal);
  o << "</g>\n";
}

void drawLine(std::ostringstream& o, const Canvas& cv, const char* id, const std::vector<Point2>& pts, const char* dash,
              double opacity) {
  o << "<polyline id='" << id << "' fill='none' stroke='" << kExecuted << "' stroke-width='2' stroke-opacity='"
    << opacity << "' stroke-dasharray='" << dash << "' stroke-linejoin='round' points='" << cv.points(pts) << "'/>\n";
}

void drawExecutedPath(std::ostringstream& o, const Canvas& cv, const Executed& e, double opacity) {
  drawLine(o, cv, "executed-path", e.hypark_driven, "none", opacity);
  if (!e.sumo_driven.empty()) drawLine(o, cv, "sumo-driven-path", e.sumo_driven, "6,4", opacity);
}

void drawTrail(std::ostringstream& o, const Canvas& cv, const CarModel& car, const std::vector<Pose2>& trail) {
  o << "<g id='ego-trail' fill='none' stroke='" << kExecuted << "' stroke-opacity='0.3' stroke-width='1'>\n";
  for (const Pose2& p : trail) o << "<polygon points='" << cv.points(svg::outline(car, p)) << "'/>\n";
  o << "</g>\n";
}

// Opens the ego's polygon with its start tag left open: the caller adds any
// attributes, ends the tag, puts its title (and animations) inside and closes it.
void openEgo(std::ostringstream& o, const Canvas& cv, const CarModel& car, const Pose2& pose,
             const std::string& id = "ego") {
  o << "<polygon id='" << id << "' fill='" << kExecuted
    << "' fill-opacity='0.55' stroke='#063d3a' stroke-width='2' points='" << cv.points(svg::outline(car, pose)) << "'";
}

void drawVehicle(std::ostringstream& o, const Canvas& cv, const NearbyVehicle& v) {
  const Point2 c = centroid(v.footprint);
  o << "<g class='vehicle' id='" << idFrom("vehicle-", v.id) << "'><title>" << svg::escape(v.id)
    << "</title>\n<polygon fill='" << kVehicleFill << "' stroke='" << kVehicleStroke << "' stroke-width='1.5' points='"
    << cv.points({v.footprint.begin(), v.footprint.end()}) << "'/>\n<text x='" << cv.x(c.x) << "' y='" << cv.y(c.y)
    << "' dy='4' font-size='11' text-anchor='middle' fill='" << kVehicleStroke << "'>" << svg::escape(v.id)
    << "</text></g>\n";
}

// ---- the legend ----------------------------------------------------------------------

// "TITLE — STATUS (REASON)": how the run ended.
std::string outcomeText(const RunRecord& run, const std::string& title) {
  std::string t = title + " — ";
  if (run.outcome) {
    t += toString(run.outcome->status);
    if (!run.outcome->reason.empty()) t += " (" + run.outcome->reason + ")";
  } else if (run.steps.empty() && !run.plans.empty()) {
    t += "plan log, no simulation";
  } else {
    t += run.truncated_tail ? "no outcome recorded (the log's tail is truncated)" : "no outcome recorded";
  }
  return svg::escape(t);
}

std::string metricsText(const RunOutcome& r) {
  std::ostringstream t;
  t.precision(2);
  t << std::fixed << "length " << r.length_m << " m, " << r.cusps << " cusps, maneuver " << r.maneuver_s << " s, yield "
    << r.yield_s << " s, " << r.replans << " replans, collisions " << r.collisions_hypark << " hypark / "
    << r.collisions_sumo << " SUMO";
  return t.str();
}

std::string planText(const RunRecord& run, const LoggedPlan* plan) {
  if (!plan) return "no plan yet";
  const auto index = plan - run.plans.data() + 1;
  std::ostringstream t;
  t.precision(2);
  t << std::fixed << "plan " << index << " of " << run.plans.size() << ": " << toString(plan->result.status);
  if (plan->result.solved())
    t << ", length " << plan->result.metrics.length_m << " m, " << plan->result.metrics.cusps << " cusps";
  else
    t << " (" << plan->result.reason << ")";
  return svg::escape(t.str());
}

std::string timeText(const RunRecord& run, double t_s) {
  const RunSpan span = runSpan(run);
  std::string text = "t = " + fixedNumber(t_s, 2) + " s (run " + fixedNumber(span.begin_s, 2) + "–" +
                     fixedNumber(span.end_s, 2) + " s)";
  const RunStep* step = lastAtOrBefore(run.steps, t_s);
  if (step && step->holding) text += ", holding for traffic";
  if (step && step->arrived) text += ", the ego has arrived";
  return text;
}

// Where the next legend line goes: one text line after the other below the scene.
class Legend {
 public:
  explicit Legend(const View& view)
      : x_(view.canvas.x(view.scene.min_x) + 10), y_(view.canvas.y(view.scene.min_y) + 22) {}
  double x() const { return x_; }
  double y() const { return y_; }
  /// A line of (escaped) text.
  void line(std::ostringstream& o, const std::string& text, const char* id) {
    o << "<text id='" << id << "' x='" << x_ << "' y='" << y_ << "' font-size='14'>" << text << "</text>\n";
    next();
  }
  void next() { y_ += 19; }

 private:
  double x_;
  double y_;
};

void drawGearKeyLine(std::ostringstream& o, Legend& legend, const LoggedPlan* plan) {
  svg::drawGearKey(o, legend.x(), legend.y());
  if (plan && !plan->result.input_paths.empty())
    o << "<text x='" << legend.x() + 290 << "' y='" << legend.y() << "' font-size='13'>thin: the "
      << plan->result.input_paths.size() << " C-PRM input paths</text>\n";
  legend.next();
}

void drawRunKeyLine(std::ostringstream& o, Legend& legend) {
  const double x = legend.x(), y = legend.y();
  o << "<line x1='" << x << "' y1='" << y - 5 << "' x2='" << x + 30 << "' y2='" << y - 5 << "' stroke='" << kExecuted
    << "' stroke-width='2'/><text x='" << x + 36 << "' y='" << y
    << "' font-size='13'>executed (dashed: SUMO's driver)</text>\n";
  o << "<rect x='" << x + 285 << "' y='" << y - 11 << "' width='24' height='12' fill='" << kExecuted
    << "' fill-opacity='0.55' stroke='#063d3a'/><text x='" << x + 315 << "' y='" << y
    << "' font-size='13'>ego</text>\n";
  o << "<rect x='" << x + 355 << "' y='" << y - 11 << "' width='24' height='12' fill='" << kVehicleFill << "' stroke='"
    << kVehicleStroke << "'/><text x='" << x + 385 << "' y='" << y << "' font-size='13'>other vehicles</text>\n";
  legend.next();
}

std::ostringstream svgStream() {
  std::ostringstream o;
  o.precision(3);
  o << std::fixed;
  return o;
}

// ---- animation -------------------------------------------------------------------------

// A span of picture time, in seconds from the start of the animation.
struct Interval {
  double from_s;
  double to_s;
};

// keyTimes are fractions of the duration; six decimals resolve a 0.1 s step
// of runs up to days long.
std::string keyTime(double at_s, double dur_s) { return fixedNumber(std::clamp(at_s / dur_s, 0.0, 1.0), 6); }

// Adds one value and its keyTime to the ';'-separated lists of an animation.
void appendKeyframe(std::string& values, std::string& times, std::string_view value, std::string_view time) {
  if (!values.empty()) values += ';', times += ';';
  values += value;
  times += time;
}

// A discrete animation of `visibility`: visible during the (sorted, disjoint)
// intervals, hidden otherwise; the last state is held at the end.
std::string visibilityAnimation(const std::vector<Interval>& shown, double dur_s) {
  std::vector<std::pair<double, const char*>> changes{{0.0, "hidden"}};
  auto change = [&](double at_s, const char* value) {
    if (at_s <= changes.back().first + kTimeEps)
      changes.back().second = value;  // same instant: the later wins
    else
      changes.emplace_back(at_s, value);
  };
  for (const Interval& i : shown) {
    change(i.from_s, "visible");
    if (i.to_s < dur_s - kTimeEps) change(i.to_s, "hidden");
  }
  std::string values, times;
  for (const auto& [at_s, value] : changes) appendKeyframe(values, times, value, keyTime(at_s, dur_s));
  return "<animate attributeName='visibility' calcMode='discrete' dur='" + fixedNumber(dur_s, 3) +
         "s' fill='freeze' values='" + values + "' keyTimes='" + times + "'/>";
}

// The `visibility` attribute an element needs before its animation runs (and
// in viewers without SMIL, such as rsvg-convert): its state at time 0.
std::string initialVisibility(const std::vector<Interval>& shown) {
  return !shown.empty() && shown.front().from_s <= kTimeEps ? "" : " visibility='hidden'";
}

// Keyframes of one attribute: its value from each time on.
struct Keyframe {
  double at_s;
  std::string value;
};

// A discrete animation of `attribute`; the first keyframe stands from time 0.
std::string stepAnimation(const char* attribute, const std::vector<Keyframe>& frames, double dur_s) {
  std::string values, times;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    // keyTimes must increase: a keyframe at the same instant replaces the one before.
    if (i + 1 < frames.size() && frames[i + 1].at_s <= frames[i].at_s + kTimeEps) continue;
    appendKeyframe(values, times, frames[i].value, values.empty() ? "0" : keyTime(frames[i].at_s, dur_s));
  }
  return "<animate attributeName='" + std::string(attribute) + "' calcMode='discrete' dur='" + fixedNumber(dur_s, 3) +
         "s' fill='freeze' values='" + values + "' keyTimes='" + times + "'/>";
}

// Intervals during which record i of `records` is in force: from its time
// until the next record's, the last one until the end.
template <class Record>
Interval inForce(const std::vector<Record>& records, std::size_t i, const RunSpan& span) {
  const double from = i == 0 ? 0.0 : records[i].t_s - span.begin_s;
  const double to = i + 1 < records.size() ? records[i + 1].t_s - span.begin_s : span.duration_s();
  return {std::max(0.0, from), to};
}

void animateWorlds(std::ostringstream& o, const Canvas& cv, const RunRecord& run, const RunSpan& span) {
  if (run.worlds.empty()) {  // a run always logs its world; keep a broken one readable
    o << "<g id='world'>\n";
    svg::drawWorld(o, cv, worldAt(run, span.begin_s));
    o << "</g>\n";
    return;
  }
  for (std::size_t i = 0; i < run.worlds.size(); ++i) {
    const std::vector<Interval> shown{inForce(run.worlds, i, span)};
    o << "<g id='world-" << i << "' class='world'" << initialVisibility(shown) << ">"
      << visibilityAnimation(shown, span.duration_s()) << "\n";
    svg::drawWorld(o, cv, run.worlds[i].world);
    o << "</g>\n";
  }
}

void animatePlans(std::ostringstream& o, const Canvas& cv, const RunRecord& run, const RunSpan& span) {
  for (std::size_t i = 0; i < run.plans.size(); ++i) {
    std::vector<Interval> shown{inForce(run.plans, i, span)};
    if (i == 0) shown[0].from_s = std::max(0.0, run.plans[0].t_s - span.begin_s);  // no plan before the first
    o << "<g id='plan-" << i << "' class='plan'" << initialVisibility(shown) << ">"
      << visibilityAnimation(shown, span.duration_s()) << "\n";
    std::string suffix = "-";
    suffix += std::to_string(i);
    drawPlan(o, cv, run.plans[i].result, suffix);
    o << "</g>\n";
  }
}

// The picture times at which each step's state begins and ends.
Interval stepInterval(const RunRecord& run, std::size_t k, const RunSpan& span) {
  const double to = k + 1 < run.steps.size() ? run.steps[k + 1].t_s - span.begin_s : span.duration_s();
  return {run.steps[k].t_s - span.begin_s, to};
}

void addShown(std::vector<Interval>& shown, const Interval& i) {
  if (!shown.empty() && i.from_s <= shown.back().to_s + kTimeEps)
    shown.back().to_s = i.to_s;
  else
    shown.push_back(i);
}

// The ego's outline from step to step. `stands_from_start`: it is shown at
// its start until its first step (a one-ego run's ego, a car parked in the
// lot from the beginning); otherwise from its first step on.
void animateCar(std::ostringstream& o, const Canvas& cv, const RunRecord& run, const RunSpan& span,
                const std::string& id, const std::string& title, bool stands_from_start) {
  const CarModel car = egoCar(run);
  const Pose2 start = startGoal(run).first;
  std::vector<Keyframe> frames{{0.0, cv.points(svg::outline(car, start))}};
  std::vector<Interval> shown;
  const double first_step_s = run.steps.front().t_s - span.begin_s;
  if (stands_from_start && first_step_s > 0) shown.push_back({0.0, first_step_s});
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const std::optional<Pose2> p = egoPose(run.steps[k]);
    if (!p) continue;
    frames.push_back({run.steps[k].t_s - span.begin_s, cv.points(svg::outline(car, *p))});
    addShown(shown, stepInterval(run, k, span));
  }
  openEgo(o, cv, car, start, id);
  o << initialVisibility(shown) << "><title>" << svg::escape(title) << "</title>"
    << stepAnimation("points", frames, span.duration_s()) << visibilityAnimation(shown, span.duration_s())
    << "</polygon>\n";
}

void animateEgo(std::ostringstream& o, const Canvas& cv, const RunRecord& run, const RunSpan& span) {
  animateCar(o, cv, run, span, "ego", "ego", true);
}

// Every other vehicle's keyframes and presence, in order of first appearance.
struct VehicleTrack {
  std::string id;
  std::vector<Keyframe> points{};
  std::vector<Keyframe> label_x{};
  std::vector<Keyframe> label_y{};
  std::vector<Interval> shown{};
};

std::vector<VehicleTrack> vehicleTracks(const Canvas& cv, const RunRecord& run, const RunSpan& span) {
  std::vector<VehicleTrack> tracks;
  for (std::size_t k = 0; k < run.steps.size(); ++k)
    for (const NearbyVehicle& v : run.steps[k].nearby) {
      auto it = std::find_if(tracks.begin(), tracks.end(), [&](const VehicleTrack& t) { return t.id == v.id; });
      if (it == tracks.end()) it = tracks.insert(tracks.end(), VehicleTrack{.id = v.id});
      const double at = run.steps[k].t_s - span.begin_s;
      const Point2 c = centroid(v.footprint);
      it->points.push_back({at, cv.points({v.footprint.begin(), v.footprint.end()})});
      it->label_x.push_back({at, fixedNumber(cv.x(c.x), 2)});
      it->label_y.push_back({at, fixedNumber(cv.y(c.y), 2)});
      addShown(it->shown, stepInterval(run, k, span));
    }
  return tracks;
}

void animateVehicles(std::ostringstream& o, const Canvas& cv, const RunRecord& run, const RunSpan& span) {
  const double dur = span.duration_s();
  o << "<g id='vehicles'>\n";
  for (const VehicleTrack& t : vehicleTracks(cv, run, span)) {
    o << "<g class='vehicle' id='" << idFrom("vehicle-", t.id) << "'" << initialVisibility(t.shown) << "><title>"
      << svg::escape(t.id) << "</title>" << visibilityAnimation(t.shown, dur) << "\n<polygon fill='" << kVehicleFill
      << "' stroke='" << kVehicleStroke << "' stroke-width='1.5' points='" << t.points.front().value << "'>"
      << stepAnimation("points", t.points, dur) << "</polygon>\n<text x='" << t.label_x.front().value << "' y='"
      << t.label_y.front().value << "' dy='4' font-size='11' text-anchor='middle' fill='" << kVehicleStroke << "'>"
      << stepAnimation("x", t.label_x, dur) << stepAnimation("y", t.label_y, dur) << svg::escape(t.id)
      << "</text></g>\n";
  }
  o << "</g>\n";
}

// A bar filling up over the run and the simulation time every second.
void animateClock(std::ostringstream& o, Legend& legend, const RunSpan& span) {
  const double dur = span.duration_s(), x = legend.x(), y = legend.y(), w = 300.0;
  o << "<g id='clock'>\n<rect x='" << x << "' y='" << y - 11 << "' width='" << w
    << "' height='12' fill='none' stroke='#999'/>\n<rect x='" << x << "' y='" << y - 11
    << "' width='0' height='12' fill='" << kExecuted
    << "' fill-opacity='0.5'><animate attributeName='width' from='0' to='" << w << "' dur='" << fixedNumber(dur, 3)
    << "s' fill='freeze'/></rect>\n";
  const std::vector<double> ticks = frameTimes(span, 1.0);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double from = ticks[i] - span.begin_s;
    const double to = i + 1 < ticks.size() ? ticks[i + 1] - span.begin_s : dur;
    const std::vector<Interval> shown{{from, to}};
    o << "<text x='" << x + w + 10 << "' y='" << y << "' font-size='14'" << initialVisibility(shown) << ">"
      << visibilityAnimation(shown, dur) << "t = " << fixedNumber(ticks[i], 1) << " s</text>\n";
  }
  o << "</g>\n";
  legend.next();
}

}  // namespace

RunSpan runSpan(const RunRecord& run) {
  if (run.worlds.empty() && run.plans.empty())
    throw std::invalid_argument("the log holds neither a world nor a plan to render");
  std::vector<double> times;
  if (run.take_over) times.push_back(run.take_over->t_s);
  for (const LoggedWorld& w : run.worlds) times.push_back(w.t_s);
  for (const LoggedPlan& p : run.plans) times.push_back(p.t_s);
  for (const RunStep& s : run.steps) times.push_back(s.t_s);
  const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
  return {*lo, *hi};
}

std::vector<double> frameTimes(const RunSpan& span, double interval_s) {
  if (!(interval_s > 0))
    throw std::invalid_argument("frame interval " + fixedNumber(interval_s, 3) + " s is not positive");
  std::vector<double> times;
  // Counted in whole intervals so that rounding does not drift over long runs.
  for (long i = 0; span.begin_s + static_cast<double>(i) * interval_s <= span.end_s + kTimeEps; ++i)
    times.push_back(span.begin_s + static_cast<double>(i) * interval_s);
  if (span.end_s - times.back() > kTimeEps) times.push_back(span.end_s);
  return times;
}

std::string renderRunSvg(const RunRecord& run, double t_s, const RunPictureOptions& options) {
  const RunSpan span = runSpan(run);
  if (!span.contains(t_s))
    throw std::invalid_argument("time " + fixedNumber(t_s, 2) + " s is outside the run (" +
                                fixedNumber(span.begin_s, 2) + "–" + fixedNumber(span.end_s, 2) + " s)");
  const View view = viewOf(run, options.pixels_per_m);
  const Canvas& cv = view.canvas;
  const CarModel car = egoCar(run);
  const LoggedPlan* plan = planAt(run, t_s);
  std::ostringstream o = svgStream();
  svg::openSvg(o, cv);
  o << "<g id='world'>\n";
  svg::drawWorld(o, cv, worldAt(run, t_s));
  o << "</g>\n<g id='plan'>\n";
  if (plan) drawPlan(o, cv, plan->result);
  o << "</g>\n";
  drawStartGoalGroup(o, cv, run);
  const Executed executed = executedUntil(run, t_s, options.trail_spacing_m);
  drawTrail(o, cv, car, executed.trail);
  drawExecutedPath(o, cv, executed, 1.0);
  o << "<g id='vehicles'>\n";
  if (const RunStep* step = lastAtOrBefore(run.steps, t_s))
    for (const NearbyVehicle& v : step->nearby) drawVehicle(o, cv, v);
  o << "</g>\n";
  if (const std::optional<Pose2> ego = egoAt(run, t_s)) {
    openEgo(o, cv, car, *ego);
    o << "><title>ego at t = " << fixedNumber(t_s, 2) << " s</title></polygon>\n";
  }
  o << "<g id='legend'>\n";
  Legend legend(view);
  legend.line(o, outcomeText(run, titleOf(run, options)), "outcome");
  if (run.outcome) legend.line(o, metricsText(*run.outcome), "metrics");
  // A plan log has no time to speak of, nor an executed path or vehicles.
  legend.line(o, run.steps.empty() ? planText(run, plan) : timeText(run, t_s) + " · " + planText(run, plan), "time");
  drawGearKeyLine(o, legend, plan);
  if (!run.steps.empty()) drawRunKeyLine(o, legend);
  o << "</g>\n</svg>\n";
  return o.str();
}

std::string renderRunAnimation(const RunRecord& run, const RunPictureOptions& options) {
  const RunSpan span = runSpan(run);
  if (run.steps.empty() || !(span.duration_s() > 0))
    throw std::invalid_argument("the log holds no simulation steps to animate (a `hypark plan` log?)");
  const View view = viewOf(run, options.pixels_per_m);
  const Canvas& cv = view.canvas;
  std::ostringstream o = svgStream();
  svg::openSvg(o, cv);
  animateWorlds(o, cv, run, span);
  animatePlans(o, cv, run, span);
  drawStartGoalGroup(o, cv, run);
  drawExecutedPath(o, cv, executedUntil(run, span.end_s, options.trail_spacing_m), 0.35);
  animateVehicles(o, cv, run, span);
  animateEgo(o, cv, run, span);
  o << "<g id='legend'>\n";
  Legend legend(view);
  legend.line(o, outcomeText(run, titleOf(run, options)), "outcome");
  if (run.outcome) legend.line(o, metricsText(*run.outcome), "metrics");
  animateClock(o, legend, span);
  drawGearKeyLine(o, legend, run.plans.empty() ? nullptr : &run.plans.back());
  drawRunKeyLine(o, legend);
  o << "</g>\n</svg>\n";
  return o.str();
}

// ---- whole-lot logs --------------------------------------------------------------

namespace {

// One car of a lot log as a one-ego record: its take-overs (the first one's
// start and goal), plans and steps.
RunRecord carRecord(const VehicleRecord& v) {
  RunRecord r;
  r.worlds = v.worlds;
  r.plans = v.plans;
  if (!v.take_overs.empty()) r.take_over = v.take_overs.front();
  r.trajectories = v.trajectories;
  r.steps = v.steps;
  if (!v.outcomes.empty()) r.outcome = v.outcomes.back();
  return r;
}

// The SUMO drivers the cars saw, one step per simulation time with every
// driver seen then (each car logs only those near it), the lot's own cars
// left out: they are drawn as what they are.
RunRecord trafficRecord(const RunRecord& lot, const std::set<std::string>& cars) {
  std::map<double, RunStep> by_time;
  for (const VehicleRecord& v : lot.vehicles)
    for (const RunStep& s : v.steps) {
      RunStep& merged = by_time[s.t_s];
      merged.t_s = s.t_s;
      for (const NearbyVehicle& n : s.nearby) {
        if (cars.count(n.id)) continue;
        if (std::none_of(merged.nearby.begin(), merged.nearby.end(),
                         [&](const NearbyVehicle& m) { return m.id == n.id; }))
          merged.nearby.push_back(n);
      }
    }
  RunRecord r;
  for (auto& [t, step] : by_time) r.steps.push_back(std::move(step));
  return r;
}

}  // namespace

std::string renderLotAnimation(const RunRecord& run, const RunPictureOptions& options) {
  std::vector<RunRecord> cars;
  std::vector<std::string> car_ids;
  for (const VehicleRecord& v : run.vehicles)
    if (!v.steps.empty() && !v.take_overs.empty()) {
      cars.push_back(carRecord(v));
      car_ids.push_back(v.vehicle);
    }
  const std::set<std::string> ids(car_ids.begin(), car_ids.end());
  if (cars.empty()) throw std::invalid_argument("the lot log holds no car that was driven (no steps to animate)");
  RunSpan span{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  Bounds b;
  std::vector<Pose2> ends;
  const LoggedWorld* first_world = nullptr;  // the earliest any car logged
  for (const RunRecord& c : cars) {
    const RunSpan cs = runSpan(c);
    span.begin_s = std::min(span.begin_s, cs.begin_s);
    span.end_s = std::max(span.end_s, cs.end_s);
    for (const LoggedWorld& w : c.worlds) b = unite(b, w.world.bounds);
    if (!c.worlds.empty() && (!first_world || c.worlds.front().t_s < first_world->t_s)) first_world = &c.worlds.front();
    ends.push_back(c.take_over->start);
    ends.push_back(c.take_over->goal);
  }
  if (!(span.duration_s() > 0)) throw std::invalid_argument("the lot log's steps span no time to animate");
  const View view = viewAround(b, cars.front().take_over->car, ends, options.pixels_per_m);
  const Canvas& cv = view.canvas;
  // The world as the first plan saw it, without the lot's own cars: those
  // parked from the start are drawn standing where it had them until they
  // leave.
  std::set<std::string> standing_at_start;
  std::ostringstream o = svgStream();
  svg::openSvg(o, cv);
  if (first_world) {
    WorldSpec world = first_world->world;
    std::vector<Obstacle> kept;
    for (const Obstacle& ob : world.obstacles)
      if (ob.kind == ObstacleKind::Car && ids.count(ob.id))
        standing_at_start.insert(ob.id);
      else
        kept.push_back(ob);
    world.obstacles = std::move(kept);
    o << "<g id='world'>\n";
    svg::drawWorld(o, cv, world);
    o << "</g>\n";
  }
  animateVehicles(o, cv, trafficRecord(run, ids), span);
  o << "<g id='cars'>\n";
  for (std::size_t i = 0; i < cars.size(); ++i) {
    const std::string& id = car_ids[i];
    animateCar(o, cv, cars[i], span, idFrom("car-", id), id, standing_at_start.count(id) > 0);
  }
  o << "</g>\n<g id='legend'>\n";
  Legend legend(view);
  const std::string title = titleOf(run, options);
  legend.line(o, svg::escape(title + " — whole lot, " + std::to_string(cars.size()) + " cars driven by hypark"),
              "outcome");
  animateClock(o, legend, span);
  drawRunKeyLine(o, legend);
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace hypark
