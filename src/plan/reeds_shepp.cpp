#include "plan/reeds_shepp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

// Notation (all in the normalised frame: start pose at the origin heading +x,
// lengths in turning radii). A word is a sequence of pieces, each a steer
// (L, S, R) and a signed length ℓ: ℓ > 0 forward, ℓ < 0 reverse. Heading
// change of a piece is steer·ℓ (dθ/ds = gear·κ), which is also the convention
// of Reeds & Shepp, so their words map to hypark segments one to one.
//
// The formulas below are derived from the centres of the unit circles the arcs
// lie on: the start's left circle is at A = (0, 1); the goal's left circle at
// (x − sinφ, y + cosφ), its right circle at (x + sinφ, y − cosφ). Where a
// left arc hands over to a right arc at heading h, the right centre is the left
// centre + 2·(sin h, −cos h). The nine base words give all 48 words of the
// paper through the three symmetries Reeds & Shepp use: timeflip (drive every
// piece in the other gear: goal (−x, y, −φ)), reflect (swap L and R: goal
// (x, −y, −φ)) and backwards (read the word in reverse order: goal
// (x cosφ + y sinφ, x sinφ − y cosφ, φ)).

namespace hypark {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = kPi / 2.0;
// A word parameter a hair on the wrong side of zero still describes an exact
// path (the pieces are driven with their signed lengths); rejecting it would
// only lose the limit case between two words to rounding.
constexpr double kSignTol = 1e-10;
// Pieces this short (in radii) are rounding noise of a degenerate word; kept,
// they would show up as spurious segments and, in reverse, spurious cusps.
// Dropping one moves the end by far less than the 1e-9 m promised.
constexpr double kTiny = 1e-12;
// Lengths this close (in radii) are ties, decided by the number of cusps.
constexpr double kTieTol = 1e-12;

enum class Steer : std::int8_t { Right = -1, Straight = 0, Left = 1 };
constexpr Steer L = Steer::Left;
constexpr Steer S = Steer::Straight;
constexpr Steer R = Steer::Right;

constexpr Steer mirror(Steer s) { return static_cast<Steer>(-static_cast<int>(s)); }

constexpr int kMaxPieces = 5;

struct Word {
  std::array<Steer, kMaxPieces> steer{};
  std::array<double, kMaxPieces> len{};  // signed, radii
  int n = 0;
};

// The goal in the normalised frame; carrying sinφ and cosφ lets the symmetry
// transforms and all formulas share one sin/cos evaluation.
struct Goal {
  double x;
  double y;
  double phi;
  double sin_phi;
  double cos_phi;
};

Goal timeflip(const Goal& g) { return {-g.x, g.y, -g.phi, -g.sin_phi, g.cos_phi}; }
Goal reflect(const Goal& g) { return {g.x, -g.y, -g.phi, -g.sin_phi, g.cos_phi}; }
Goal backwards(const Goal& g) {
  return {g.x * g.cos_phi + g.y * g.sin_phi, g.x * g.sin_phi - g.y * g.cos_phi, g.phi, g.sin_phi, g.cos_phi};
}

// Arguments here are sums of a few angles of at most 2π each, so a fold or two
// is cheaper than the general std::remainder behind normalizeAngle.
double mod2pi(double a) {
  constexpr double kTwoPi = 2.0 * kPi;
  while (a > kPi) a -= kTwoPi;
  while (a <= -kPi) a += kTwoPi;
  return a;
}
bool nonNeg(double a) { return a >= -kSignTol; }
bool nonPos(double a) { return a <= kSignTol; }

// Angles are handled as unnormalised complex numbers z (the angle is arg z) as
// long as possible: a product adds angles and the sign of an angle is the sign
// of Im z, so a word whose pieces have the wrong signs is rejected without
// evaluating atan2, which is most of the cost of this file.
struct Dir {
  double re;
  double im;
  double arg() const { return std::atan2(im, re); }
};
Dir operator*(Dir a, Dir b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
Dir conj(Dir a) { return {a.re, -a.im}; }
Dir expI(double cos_a, double sin_a) { return {cos_a, sin_a}; }

// Conservative forms of nonNeg(arg z) and nonPos(arg z): never false where the
// exact test on the atan2 result could be true.
bool maybeNonNeg(Dir z) { return z.im >= 0.0 || (z.re > 0.0 && -z.im <= 2.0 * kSignTol * z.re); }
bool maybeNonPos(Dir z) { return z.im <= 0.0 || (z.re > 0.0 && z.im <= 2.0 * kSignTol * z.re); }

// Each base formula writes the signed piece lengths of its word to p and
// returns whether the word exists with the signs its name promises. `bound`
// is the length to beat: a word provably longer is rejected as soon as that
// is known, before its remaining trigonometry is evaluated. The exact sign
// tests run on the final values, so the pre-checks only save time.

// L+ S+ L+ (t + v = φ): the straight joins the two left circles along their
// outer tangent, in direction t.
//
// For a goal much nearer than a radius (nearly straight ahead), zt is tiny
// while its components carry the rounding of `1 − cos φ`, a few ulps of 1:
// t is then only known to ~ε/|zt|, and a fixed tolerance rejected the word on
// one side (a goal 1e-6 radii ahead got the 2.4× longer loop, the way back
// the straight).
bool lpSpLp(const Goal& g, double bound, double* p) {
  const Dir zt{g.x - g.sin_phi, g.y - 1.0 + g.cos_phi};
  const double u = std::sqrt(zt.re * zt.re + zt.im * zt.im);
  const double sign_tol = kSignTol + 8.0 * std::numeric_limits<double>::epsilon() / u;
  const auto atLeast = [&](Dir z) { return z.im >= 0.0 || (z.re > 0.0 && -z.im <= 2.0 * sign_tol * z.re); };
  if (!atLeast(zt) || !atLeast(expI(g.cos_phi, g.sin_phi) * conj(zt))) return false;
  if (u > bound) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = u;
  p[2] = mod2pi(g.phi - t);
  return p[0] >= -sign_tol && p[2] >= -sign_tol;
}

// L+ S+ R+ (t − v = φ): inner tangent between the start's left and the goal's
// right circle; centre difference = e^{it}·(u − 2i).
bool lpSpRp(const Goal& g, double bound, double* p) {
  const double dx = g.x + g.sin_phi;
  const double dy = g.y - 1.0 - g.cos_phi;
  const double d2 = dx * dx + dy * dy;
  if (d2 < 4.0) return false;
  const double u = std::sqrt(d2 - 4.0);
  if (u > bound) return false;
  const Dir zt = Dir{dx, dy} * Dir{u, 2.0};
  if (!maybeNonNeg(zt) || !maybeNonNeg(zt * expI(g.cos_phi, -g.sin_phi))) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = u;
  p[2] = mod2pi(t - g.phi);
  return nonNeg(p[0]) && nonNeg(p[2]);
}

// L+ R− L± (t − u + v = φ): three tangent circles; the left centres are
// d = 4·sin(|u|/2) apart, |u| <= π, and t = arg(centre difference) + π − |u|/2.
bool lpRmL(const Goal& g, double bound, double* p) {
  const double dx = g.x - g.sin_phi;
  const double dy = g.y - 1.0 + g.cos_phi;
  const double d2 = dx * dx + dy * dy;
  if (d2 > 16.0) return false;
  const double sin_half = 0.25 * std::sqrt(d2);
  const Dir zt = Dir{dx, dy} * Dir{-std::sqrt(1.0 - sin_half * sin_half), sin_half};
  if (!maybeNonNeg(zt)) return false;
  const double u = -2.0 * std::asin(sin_half);
  if (-u > bound) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = u;
  p[2] = mod2pi(g.phi - t + u);
  return nonNeg(p[0]);
}

// L+ R+u L−u R− (t − 2u − v = φ): centre difference = 2(2cos u − 1)·
// (sin(t−u), −cos(t−u)), so t = arg(centre difference) + π/2 + u.
bool lpRupLumRm(const Goal& g, double bound, double* p) {
  const double dx = g.x + g.sin_phi;
  const double dy = g.y - 1.0 - g.cos_phi;
  const double d2 = dx * dx + dy * dy;
  if (d2 > 4.0) return false;
  const double cos_u = 0.25 * (2.0 + std::sqrt(d2));
  const double sin_u = std::sqrt(1.0 - cos_u * cos_u);
  const Dir zt = Dir{-dy, dx} * Dir{cos_u, sin_u};
  // v = t − 2u − φ
  const Dir zv = zt * Dir{2.0 * cos_u * cos_u - 1.0, -2.0 * sin_u * cos_u} * expI(g.cos_phi, -g.sin_phi);
  if (!maybeNonNeg(zt) || !maybeNonPos(zv)) return false;
  const double u = std::acos(cos_u);
  if (2.0 * u > bound) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = u;
  p[2] = -u;
  p[3] = mod2pi(t - 2.0 * u - g.phi);
  return nonNeg(p[0]) && nonPos(p[3]);
}

// L+ R−u L−u R+ (t − v = φ) with |u| <= π/2: |centre difference|² =
// 20 − 16 cos u and t = arg(centre difference) + π/2 + arg(2 − cos u + i·sin u).
bool lpRumLumRp(const Goal& g, double bound, double* p) {
  const double dx = g.x + g.sin_phi;
  const double dy = g.y - 1.0 - g.cos_phi;
  const double cos_u = (20.0 - dx * dx - dy * dy) / 16.0;
  if (cos_u < 0.0 || cos_u > 1.0) return false;
  const double sin_u = std::sqrt(1.0 - cos_u * cos_u);
  const Dir zt = Dir{-dy, dx} * Dir{2.0 - cos_u, sin_u};
  if (!maybeNonNeg(zt) || !maybeNonNeg(zt * expI(g.cos_phi, -g.sin_phi))) return false;
  const double u = std::atan2(sin_u, cos_u);
  if (2.0 * u > bound) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = -u;
  p[2] = -u;
  p[3] = mod2pi(t - g.phi);
  return nonNeg(p[0]) && nonNeg(p[3]);
}

// L+ R−(π/2) S− L− (t + π/2 + v = φ): centre difference = e^{it}·(−2 − i(2 − u)).
bool lpRmSmLm(const Goal& g, double bound, double* p) {
  const double dx = g.x - g.sin_phi;
  const double dy = g.y - 1.0 + g.cos_phi;
  const double d2 = dx * dx + dy * dy;
  if (d2 < 4.0) return false;
  const double w = std::sqrt(d2 - 4.0);  // 2 − u
  const double u = 2.0 - w;
  if (!nonPos(u) || kHalfPi - u > bound) return false;
  const Dir zt = Dir{dx, dy} * Dir{-2.0, w};
  // v = φ − t − π/2
  if (!maybeNonNeg(zt) || !maybeNonPos(expI(g.sin_phi, -g.cos_phi) * conj(zt))) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = -kHalfPi;
  p[2] = u;
  p[3] = mod2pi(g.phi - t - kHalfPi);
  return nonNeg(p[0]) && nonPos(p[3]);
}

// L+ R−(π/2) S− R− (t + π/2 − v = φ): centre difference = (2 − u)·(sin t, −cos t).
bool lpRmSmRm(const Goal& g, double bound, double* p) {
  const double dx = g.x + g.sin_phi;
  const double dy = g.y - 1.0 - g.cos_phi;
  const double u = 2.0 - std::sqrt(dx * dx + dy * dy);
  if (!nonPos(u) || kHalfPi - u > bound) return false;
  const Dir zt{-dy, dx};
  // v = t + π/2 − φ
  if (!maybeNonNeg(zt) || !maybeNonPos(zt * expI(g.sin_phi, g.cos_phi))) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = -kHalfPi;
  p[2] = u;
  p[3] = mod2pi(t + kHalfPi - g.phi);
  return nonNeg(p[0]) && nonPos(p[3]);
}

// L+ R−(π/2) S− L−(π/2) R+ (t − v = φ): centre difference = e^{it}·(−2 − i(4 − u)).
bool lpRmSLmRp(const Goal& g, double bound, double* p) {
  const double dx = g.x + g.sin_phi;
  const double dy = g.y - 1.0 - g.cos_phi;
  const double d2 = dx * dx + dy * dy;
  if (d2 < 4.0) return false;
  const double w = std::sqrt(d2 - 4.0);  // 4 − u
  const double u = 4.0 - w;
  if (!nonPos(u) || kPi - u > bound) return false;
  const Dir zt = Dir{dx, dy} * Dir{-2.0, w};
  if (!maybeNonNeg(zt) || !maybeNonNeg(zt * expI(g.cos_phi, -g.sin_phi))) return false;
  const double t = zt.arg();
  p[0] = t;
  p[1] = -kHalfPi;
  p[2] = u;
  p[3] = -kHalfPi;
  p[4] = mod2pi(t - g.phi);
  return nonNeg(p[0]) && nonNeg(p[4]);
}

using Formula = bool (*)(const Goal&, double, double*);

struct Family {
  Formula formula;
  std::array<Steer, kMaxPieces> steer;
  int n;
  bool backwards;  // read the word in reverse order (CC|C, CSC|C, ...)
};

// 11 base words × {identity, timeflip, reflect, both} = 44 formula instances,
// covering the 48 words of the paper (L+R−L± yields both C|C|C and C|CC).
// CSC comes first: it wins most far goals and so tightens the bound early.
constexpr std::array<Family, 11> kFamilies{{
    {lpSpLp, {L, S, L}, 3, false},
    {lpSpRp, {L, S, R}, 3, false},
    {lpRmSmLm, {L, R, S, L}, 4, false},
    {lpRmSmRm, {L, R, S, R}, 4, false},
    {lpRmSmLm, {L, R, S, L}, 4, true},
    {lpRmSmRm, {L, R, S, R}, 4, true},
    {lpRmL, {L, R, L}, 3, false},
    {lpRmL, {L, R, L}, 3, true},
    {lpRupLumRm, {L, R, L, R}, 4, false},
    {lpRumLumRp, {L, R, L, R}, 4, false},
    {lpRmSLmRp, {L, R, S, L, R}, 5, false},
}};

// Visits the words of kFamilies[I..]; unrolled at compile time so that each
// formula is inlined rather than called through a pointer.
template <std::size_t I, class Visit>
void visitFamilies(const Goal* fwd, const Goal* bwd, const double& bound, Visit& visit) {
  if constexpr (I < kFamilies.size()) {
    constexpr Family fam = kFamilies[I];
    const Goal* goals = fam.backwards ? bwd : fwd;
    for (int k = 0; k < 4; ++k) {
      double p[kMaxPieces];
      if (!fam.formula(goals[k], bound, p)) continue;
      const bool flip = (k & 1) != 0;
      const bool refl = (k & 2) != 0;
      Word w;
      w.n = fam.n;
      for (int i = 0; i < fam.n; ++i) {
        const int j = fam.backwards ? fam.n - 1 - i : i;
        w.len[j] = flip ? -p[i] : p[i];
        w.steer[j] = refl ? mirror(fam.steer[i]) : fam.steer[i];
      }
      visit(w);
    }
    visitFamilies<I + 1>(fwd, bwd, bound, visit);
  }
}

// Calls visit(word) for every word that exists and is not known to be longer
// than `bound`; visit may lower `bound` (by reference) as it goes.
template <class Visit>
void forEachWord(const Goal& g, const double& bound, Visit&& visit) {
  const Goal gf = timeflip(g);
  const Goal fwd[4] = {g, gf, reflect(g), reflect(gf)};
  const Goal gb = backwards(g);
  const Goal gbf = timeflip(gb);
  const Goal bwd[4] = {gb, gbf, reflect(gb), reflect(gbf)};
  visitFamilies<0>(fwd, bwd, bound, visit);
}

double totalLength(const Word& w) {
  double sum = 0.0;
  for (int i = 0; i < w.n; ++i) sum += std::abs(w.len[i]);
  return sum;
}

int cusps(const Word& w) {
  int count = 0;
  double prev = 0.0;
  for (int i = 0; i < w.n; ++i) {
    if (std::abs(w.len[i]) <= kTiny) continue;
    if (prev != 0.0 && (prev > 0.0) != (w.len[i] > 0.0)) ++count;
    prev = w.len[i];
  }
  return count;
}

Path buildPath(const Word& w, const Pose2& from, double radius) {
  // Merge neighbours on the same circle in the same gear (left over once a
  // tiny piece between them is dropped) so degenerate words give few segments.
  std::array<Steer, kMaxPieces> steer{};
  std::array<double, kMaxPieces> len{};
  int n = 0;
  for (int i = 0; i < w.n; ++i) {
    if (std::abs(w.len[i]) <= kTiny) continue;
    if (n > 0 && steer[n - 1] == w.steer[i] && (len[n - 1] > 0.0) == (w.len[i] > 0.0)) {
      len[n - 1] += w.len[i];
    } else {
      steer[n] = w.steer[i];
      len[n] = w.len[i];
      ++n;
    }
  }
  Path path;
  Pose2 pose = from;
  const double kappa = 1.0 / radius;
  for (int i = 0; i < n; ++i) {
    const Segment seg{.start = pose,
                      .length_m = std::abs(len[i]) * radius,
                      .curvature = static_cast<int>(steer[i]) * kappa,
                      .gear = len[i] > 0.0 ? Gear::Forward : Gear::Reverse};
    path.append(seg);
    pose = seg.end();
  }
  return path;
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void validate(const char* fn, const Pose2& from, const Pose2& to, double radius) {
  const auto finite = [fn](const char* name, double v) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string(fn) + ": " + name + " must be finite, got " + format(v));
  };
  finite("from.x", from.x);
  finite("from.y", from.y);
  finite("from.theta", from.theta);
  finite("to.x", to.x);
  finite("to.y", to.y);
  finite("to.theta", to.theta);
  // A subnormal radius is > 0, but its curvature 1/r is infinite.
  if (!(std::isfinite(radius) && radius > 0.0 && std::isfinite(1.0 / radius))) {
    throw std::invalid_argument(std::string(fn) + ": turning_radius_m must be finite and > 0 with a finite 1/r, got " +
                                format(radius));
  }
  for (const double v : {from.x, from.y, to.x, to.y})
    if (!(std::abs(v) <= kLocalPlannerMaxCoordinate_m))
      throw std::invalid_argument(std::string(fn) + ": coordinate " + format(v) + " is beyond " +
                                  format(kLocalPlannerMaxCoordinate_m) + " m");
  // Not a NaN test: an overflowing difference is +inf and fails it too.
  const double radii = std::hypot(to.x - from.x, to.y - from.y) / radius;
  if (!(radii <= kReedsSheppMaxRadii))
    throw std::invalid_argument(std::string(fn) + ": the poses are " + format(radii) +
                                " turning radii apart, more than " + format(kReedsSheppMaxRadii));
  if (!std::isfinite((radii + kReedsSheppTurnsRadii) * radius))
    throw std::invalid_argument(std::string(fn) + ": turning_radius_m " + format(radius) +
                                " is so large that the path's length in metres overflows");
}

Goal normalisedGoal(const Pose2& from, const Pose2& to, double radius) {
  const Pose2 local = toLocal(from, to);
  return {local.x / radius, local.y / radius, local.theta, std::sin(local.theta), std::cos(local.theta)};
}

// The winner: shortest, fewer cusps among ties.
Word shortestWord(const Goal& g) {
  Word best;
  double best_len = std::numeric_limits<double>::infinity();
  double bound = best_len;  // ties must still be visited
  int best_cusps = 0;
  forEachWord(g, bound, [&](const Word& w) {
    const double len = totalLength(w);
    if (len < best_len - kTieTol) {
      best = w;
      best_len = len;
      best_cusps = cusps(w);
    } else if (len <= best_len + kTieTol) {
      const int c = cusps(w);
      if (c < best_cusps) {
        best = w;
        best_len = std::min(best_len, len);
        best_cusps = c;
      }
    }
    bound = best_len + kTieTol;
  });
  return best;
}

}  // namespace

Path reedsSheppShortest(const Pose2& from, const Pose2& to, double turning_radius_m) {
  validate("reedsSheppShortest", from, to, turning_radius_m);
  const Word best = shortestWord(normalisedGoal(from, to, turning_radius_m));
  return buildPath(best, from, turning_radius_m);
}

double reedsSheppLength(const Pose2& from, const Pose2& to, double turning_radius_m) {
  validate("reedsSheppLength", from, to, turning_radius_m);
  double best = std::numeric_limits<double>::infinity();
  forEachWord(normalisedGoal(from, to, turning_radius_m), best,
              [&](const Word& w) { best = std::min(best, totalLength(w)); });
  return best * turning_radius_m;
}

std::vector<Path> reedsSheppCandidates(const Pose2& from, const Pose2& to, double turning_radius_m) {
  validate("reedsSheppCandidates", from, to, turning_radius_m);
  std::vector<Path> out;
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  forEachWord(normalisedGoal(from, to, turning_radius_m), kNoBound,
              [&](const Word& w) { out.push_back(buildPath(w, from, turning_radius_m)); });
  return out;
}

}  // namespace hypark
