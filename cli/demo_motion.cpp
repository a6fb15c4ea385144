#include "cli/demo_motion.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "anim/sample.h"
#include "hanim/forward_kinematics.h"
#include "ik/body_frame.h"
#include "ik/dofs.h"
#include "ik/fixed_points.h"
#include "ik/model.h"
#include "ik/task.h"

namespace hanim::cli {
namespace demo_motion_detail {

constexpr double kPi = std::numbers::pi;
constexpr double kLift = 0.04;  // mid-swing ankle lift, in hip heights

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

std::optional<ik::Effector> firstOf(const Humanoid& h, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (auto e = ik::findEffector(h, n)) return e;
  return std::nullopt;
}

Pose blend(const Pose& a, const Pose& b, double w) {
  Pose p = a;
  for (int j = 0; j < a.jointCount(); ++j) {
    p.rotation[j] = anim::slerpShortest(a.rotation[j], b.rotation[j], w);
    p.translation[j] = a.translation[j] + w * (b.translation[j] - a.translation[j]);
  }
  return p;
}

// The feet: ankle centre and heel / midfoot, both feet.
struct Feet {
  ik::Effector left[2], right[2];
};

// One whole-body solver, warm-started from frame to frame.
class Solver {
 public:
  explicit Solver(const Humanoid& h)
      : h_(h),
        model_(ik::makeIkModel(h, {.joints = {}, .rootRotation = true, .rootTranslation = true})),
        data_(ik::makeIkData(model_)) {}

  ik::IkResult solve(const Pose& start, const std::vector<ik::Task>& tasks) {
    ik::setPose(model_, start, data_);
    return ik::solve(model_, tasks, data_,
                     {.method = ik::Method::Prioritized, .maxIterations = 200, .restarts = 0});
  }
  const Pose& pose() const { return data_.pose; }

 private:
  const Humanoid& h_;
  ik::IkModel model_;
  ik::IkData data_;
};

// Fixed feet (priority 1) where they are in `at`.
void addFeet(const Humanoid& h, const Pose& at, const Feet& feet, std::vector<ik::Task>& tasks) {
  for (const ik::Effector& e : {feet.left[0], feet.left[1], feet.right[0], feet.right[1]})
    tasks.push_back(ik::fixedPointTask(h, at, e, 1));
}

// The gait, as keys over one cycle u ∈ [0, 1): at u = 0 the left heel strikes with the left
// leg forward; the left foot supports during [0, ½), the right during [½, 1). Flexion is about
// the joint's X axis: negative swings a limb forward (H-Anim: +Z forward, +Y up).
struct Gait {
  double hip = 0.40, knee = 0.75, shoulder = 0.30, elbow = 0.25;  // radians
};

// Flexion turns about the figure's left axis (negative: the limb swings forward).
anim::Track flexionTrack(const Humanoid& h, const Pose& rest, const ik::BodyFrame& body, int joint,
                         const std::function<double(double)>& angle) {
  const Vec3 axis = ik::jointLocalAxis(h, rest, joint, body.left);
  anim::Track t;
  t.index = joint;
  t.targetName = h.joints[joint].name;
  const int keys = 17;
  for (int k = 0; k < keys; ++k) {
    const double u = static_cast<double>(k) / (keys - 1);
    t.keys.push_back(u);
    t.rotations.push_back(rest.rotation[joint] * Quat(Eigen::AngleAxisd(angle(u), axis)));
  }
  return t;
}

}  // namespace demo_motion_detail

DemoMotion makeDemoMotion(const Humanoid& h, const DemoOptions& options) {
  using namespace demo_motion_detail;
  DemoMotion out;
  const auto lAnkle = firstOf(h, {"l_talocrural"}), rAnkle = firstOf(h, {"r_talocrural"});
  const auto lHeel = firstOf(h, {"l_tarsometatarsal_2", "l_subtalar", "l_metatarsophalangeal_2"});
  const auto rHeel = firstOf(h, {"r_tarsometatarsal_2", "r_subtalar", "r_metatarsophalangeal_2"});
  const auto rWrist = firstOf(h, {"r_radiocarpal"}), rShoulder = firstOf(h, {"r_shoulder"});
  const auto rElbow = firstOf(h, {"r_elbow"});
  const int lHip = ik::resolveJoint(h, "l_hip"), rHip = ik::resolveJoint(h, "r_hip");
  const int lKnee = ik::resolveJoint(h, "l_knee"), rKnee = ik::resolveJoint(h, "r_knee");
  const int lSh = ik::resolveJoint(h, "l_shoulder"), rSh = ik::resolveJoint(h, "r_shoulder");
  const int lEl = ik::resolveJoint(h, "l_elbow"), rEl = ik::resolveJoint(h, "r_elbow");
  int root = -1;
  for (int j = 0; j < h.jointCount() && root < 0; ++j)
    if (h.parents[j] < 0) root = j;
  if (!lAnkle || !rAnkle || !lHeel || !rHeel || !rWrist || !rShoulder || !rElbow || lHip < 0 ||
      rHip < 0 || lKnee < 0 || rKnee < 0 || lSh < 0 || rSh < 0 || lEl < 0 || rEl < 0 || root < 0) {
    out.error =
        "the demo needs a root, hips, knees, ankles, feet, shoulders, elbows and a right "
        "wrist";
    return out;
  }
  const Feet feet{{*lAnkle, *lHeel}, {*rAnkle, *rHeel}};
  const ik::Effector rootCentre = ik::jointCentre(h, root);
  const double dt = 1.0 / options.fps;
  const Pose rest = restPose(h);
  const ik::BodyFrame body = ik::bodyFrame(h, rest);
  auto footPoints = [&](const Pose& p) {
    std::vector<Vec3> v;
    for (const ik::Effector& e : {feet.left[0], feet.left[1], feet.right[0], feet.right[1]})
      v.push_back(ik::effectorPosition(h, p, e));
    return v;
  };
  const std::vector<Vec3> restFeet = footPoints(rest);

  // Key pose 1: seated (ik/fixed_points.h: feet fixed, root onto the seat, hands on knees).
  Pose seated = rest;
  const ik::SeatResult seat = ik::seatHumanoid(h, seated, {.seatHeight = options.seatHeight});
  out.seatStatus = seat.lower.status;
  if (!seat.ok()) {
    out.error = "seating failed: " + std::string(ik::statusName(seat.lower.status));
    return out;
  }

  Solver solver(h);
  auto append = [&](const Pose& p) { out.frames.push_back(p); };
  auto frameCount = [&](double seconds) {
    return std::max(2, static_cast<int>(std::lround(seconds * options.fps)));
  };

  // Phase "sit": the root follows a straight line down to the seat, the feet stay fixed, the
  // posture blends from standing to the seated key pose.
  const Vec3 root0 = ik::effectorPosition(h, rest, rootCentre);
  const Vec3 root1 = ik::effectorPosition(h, seated, rootCentre);
  const double t0 = 0;
  const int nSit = frameCount(1.5);
  std::vector<Pose> sitFrames;
  Pose current = rest;
  for (int i = 0; i < nSit; ++i) {
    const double s = smoothstep(static_cast<double>(i) / (nSit - 1));
    std::vector<ik::Task> tasks;
    addFeet(h, rest, feet, tasks);
    tasks.push_back(ik::positionTask(rootCentre, root0 + s * (root1 - root0), 1));
    tasks.push_back(ik::postureTask(blend(rest, seated, s), 2));
    if (i == 0) {
      sitFrames.push_back(rest);
      continue;
    }
    // Started from the blended posture, not the previous frame: straight legs at rest are
    // singular for lowering the root, and the seated key pose's bent knees lead out of it.
    solver.solve(blend(rest, seated, s), tasks);
    current = solver.pose();
    sitFrames.push_back(current);
  }
  for (const Pose& p : sitFrames) append(p);
  out.phases.push_back({"sit", t0, (out.frames.size() - 1) * dt});
  const Pose seatedReached = current;

  // Phase "reach": feet and pelvis fixed (priority 1), the right wrist to a point in front of
  // the right shoulder at 80 % of the arm's length (priority 2), the seated posture last.
  const Vec3 shoulder = ik::effectorPosition(h, seatedReached, *rShoulder);
  const double arm = (ik::effectorPosition(h, seatedReached, *rElbow) - shoulder).norm() +
                     (ik::effectorPosition(h, seatedReached, *rWrist) -
                      ik::effectorPosition(h, seatedReached, *rElbow))
                         .norm();
  out.reachTarget = shoulder + arm * (-0.15 * body.left + 0.25 * body.up + 0.75 * body.forward);
  const Vec3 wrist0 = ik::effectorPosition(h, seatedReached, *rWrist);
  const int nReach = frameCount(1.0);
  std::vector<Pose> reachFrames;
  double reachStart = out.phases.back().end;
  for (int i = 1; i < nReach; ++i) {
    const double s = smoothstep(static_cast<double>(i) / (nReach - 1));
    std::vector<ik::Task> tasks;
    addFeet(h, rest, feet, tasks);
    tasks.push_back(ik::fixedPointTask(h, seatedReached, rootCentre, 1));
    tasks.push_back(ik::positionTask(*rWrist, wrist0 + s * (out.reachTarget - wrist0), 2));
    tasks.push_back(ik::postureTask(seatedReached, 3));
    const ik::IkResult r = solver.solve(current, tasks);
    current = solver.pose();
    reachFrames.push_back(current);
    if (i == nReach - 1) {
      out.reachStatus = r.status;
      out.reachResidual = r.residuals[5].position;
    }
  }
  for (const Pose& p : reachFrames) append(p);
  out.phases.push_back({"reach", reachStart, (out.frames.size() - 1) * dt});
  // Hold the reach for half a second, then go back the way it came, then stand up.
  const double holdStart = out.phases.back().end;
  for (int i = 0; i < frameCount(0.5) - 1; ++i) append(current);
  out.phases.push_back({"hold", holdStart, (out.frames.size() - 1) * dt});
  const double returnStart = out.phases.back().end;
  for (auto it = reachFrames.rbegin() + 1; it != reachFrames.rend(); ++it) append(*it);
  append(seatedReached);
  out.phases.push_back({"return", returnStart, (out.frames.size() - 1) * dt});
  const double standStart = out.phases.back().end;
  for (auto it = sitFrames.rbegin() + 1; it != sitFrames.rend(); ++it) append(*it);
  out.phases.push_back({"stand", standStart, (out.frames.size() - 1) * dt});
  for (const Pose& p : out.frames)
    for (std::size_t k = 0; const Vec3& f : footPoints(p))
      out.seatedFootDrift = std::max(out.seatedFootDrift, (f - restFeet[k++]).norm());

  // Phase "walk": the gait cycle as keyframes (a Clip sampled per frame, eased in over the
  // first step and out over the last), then the fixed point: during each stance the root moves
  // so that the support ankle stays where it touched down.
  const Gait g;
  const double cycle = 2 * options.stepTime;
  anim::Clip gait;
  gait.name = "gait";
  gait.timing.cycleInterval = cycle;
  gait.timing.loop = true;
  auto add = [&](int joint, std::function<double(double)> f) {
    gait.tracks.push_back(flexionTrack(h, rest, body, joint, f));
  };
  const auto c = [](double u) { return std::cos(2 * kPi * u); };
  // Flexed in the swing half [½, 1), and still bent late in the swing (a square root of the
  // sine), so that the swing foot clears the ground until it straightens at heel strike.
  const auto swingKnee = [](double u) {
    return u < 0.5 ? 0.0 : std::sqrt(std::max(0.0, std::sin(2 * kPi * (u - 0.5))));
  };
  add(lHip, [&](double u) { return -g.hip * c(u); });
  add(rHip, [&](double u) { return g.hip * c(u); });
  add(lKnee, [&](double u) { return g.knee * swingKnee(u); });
  add(rKnee, [&](double u) { return g.knee * swingKnee(std::fmod(u + 0.5, 1.0)); });
  add(lSh, [&](double u) { return g.shoulder * c(u); });
  add(rSh, [&](double u) { return -g.shoulder * c(u); });
  add(lEl, [&](double) { return -g.elbow; });
  add(rEl, [&](double) { return -g.elbow; });

  const double walkStart = out.phases.back().end;
  const double walkTime = (options.steps + 1) * options.stepTime;
  const int nWalk = frameCount(walkTime);
  const double u0 = 0.25;  // mid-stance of the left foot: legs under the body
  Pose pose = rest;
  int support = -1;  // 0 left, 1 right
  Vec3 anchor = Vec3::Zero();
  const double ground = std::min(restFeet[0].y(), restFeet[2].y());
  const Vec3 start = ik::effectorPosition(h, rest, rootCentre);
  Vec3 rootShift = Vec3::Zero();
  for (int i = 1; i < nWalk; ++i) {
    const double t = i * dt;
    const double w = smoothstep(t / options.stepTime) *
                     smoothstep((walkTime - t) / options.stepTime);  // ease in and out
    const double u = std::fmod(u0 + t / cycle, 1.0);
    Pose keyed = rest;
    anim::sampleClipAtFraction(h, gait, u, keyed);
    pose = blend(rest, keyed, w);
    pose.translation[root] = rest.translation[root] + rootShift;
    const int want = u < 0.5 ? 0 : 1;
    const ik::Effector& ankle = want == 0 ? feet.left[0] : feet.right[0];
    if (want != support) {  // touch-down: the new support ankle is planted on the ground
      anchor = ik::effectorPosition(h, pose, ankle);
      anchor.y() = std::max(ground, anchor.y() - 0.0);
      if (support >= 0) ++out.supportSwitches;
      support = want;
    }
    const Vec3 now = ik::effectorPosition(h, pose, ankle);
    // The root translation moves every joint rigidly (no root rotation in the gait), so one
    // correction puts the support ankle exactly on its anchor.
    const Vec3 fix = anchor - now;
    rootShift += fix;
    pose.translation[root] += fix;
    out.stanceSlide =
        std::max(out.stanceSlide, (ik::effectorPosition(h, pose, ankle) - anchor).norm());
    // Foot clearance: the swing leg's knee bends a little more wherever its ankle would dip
    // below its standing height plus a lift that peaks mid-swing (the root is lower than
    // standing while the legs are apart, and straight-legged avatars would skim the floor).
    const ik::Effector& swingAnkle = want == 0 ? feet.right[0] : feet.left[0];
    const int swingJoint = want == 0 ? rKnee : lKnee;
    const double swing = want == 0 ? 2 * u : 2 * u - 1;  // progress of the swing, 0 to 1
    const double clear = (want == 0 ? restFeet[2].y() : restFeet[0].y()) +
                         kLift * body.hipHeight * std::sin(kPi * swing);
    const Vec3 kneeAxis = ik::jointLocalAxis(h, pose, swingJoint, body.left);
    for (int k = 0; k < 100 && ik::effectorPosition(h, pose, swingAnkle).y() < clear; ++k)
      pose.rotation[swingJoint] =
          (pose.rotation[swingJoint] * Quat(Eigen::AngleAxisd(0.01, kneeAxis))).normalized();
    append(pose);
  }
  out.walkAdvance = (ik::effectorPosition(h, pose, rootCentre) - start).dot(body.forward);
  out.phases.push_back({"walk", walkStart, (out.frames.size() - 1) * dt});

  // The clip: one rotation track per joint that moves, the root's translation, keys per frame.
  anim::Clip& clip = out.clip;
  clip.name = "Demo";
  clip.source = "TimeSensor";
  clip.timing.cycleInterval = (out.frames.size() - 1) * dt;
  clip.timing.loop = true;
  const std::size_t n = out.frames.size();
  for (int j = 0; j < h.jointCount(); ++j) {
    bool moves = false;
    for (const Pose& p : out.frames)
      moves |= p.rotation[j].angularDistance(rest.rotation[j]) > 1e-9;
    if (moves) {
      anim::Track t;
      t.index = j;
      t.targetName = h.joints[j].name;
      for (std::size_t i = 0; i < n; ++i) {
        t.keys.push_back(static_cast<double>(i) / (n - 1));
        t.rotations.push_back(out.frames[i].rotation[j]);
      }
      clip.tracks.push_back(std::move(t));
    }
    bool shifts = false;
    for (const Pose& p : out.frames)
      shifts |= (p.translation[j] - rest.translation[j]).norm() > 1e-12;
    if (shifts) {
      anim::Track t;
      t.index = j;
      t.targetName = h.joints[j].name;
      t.field = anim::ChannelField::Translation;
      for (std::size_t i = 0; i < n; ++i) {
        t.keys.push_back(static_cast<double>(i) / (n - 1));
        t.vectors.push_back(out.frames[i].translation[j]);
      }
      clip.tracks.push_back(std::move(t));
    }
  }
  return out;
}

}  // namespace hanim::cli
