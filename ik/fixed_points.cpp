#include "ik/fixed_points.h"

#include <cmath>
#include <optional>

#include "ik/dofs.h"

namespace hanim::ik {

std::vector<Task> fixedPointTasks(const Humanoid& h, const Pose& pose,
                                  const std::vector<std::string>& names, int priority,
                                  std::vector<std::string>* missing) {
  std::vector<Task> out;
  for (const std::string& n : names) {
    if (std::optional<Effector> e = findEffector(h, n))
      out.push_back(fixedPointTask(h, pose, *e, priority));
    else if (missing)
      missing->push_back(n);
  }
  return out;
}

namespace {

std::optional<Effector> firstOf(const Humanoid& h, std::initializer_list<std::string_view> names) {
  for (std::string_view n : names)
    if (auto e = findEffector(h, n)) return e;
  return std::nullopt;
}

// The solver's start: hips and knees a little flexed. Legs straight at rest (common in glTF
// avatars) are singular for lowering the root: the knee's motion has no component along the
// leg there, so a solver started from them may not find the bend at all.
Pose bentLegs(const Humanoid& h, const Pose& pose, const BodyFrame& body) {
  Pose p = pose;
  for (auto [name, angle] : {std::pair{"l_hip", -0.15}, std::pair{"r_hip", -0.15},
                             std::pair{"l_knee", 0.3}, std::pair{"r_knee", 0.3}}) {
    const int j = resolveJoint(h, name);
    if (j < 0) continue;
    const Vec3 axis = jointLocalAxis(h, pose, j, body.left);
    p.rotation[j] = (p.rotation[j] * Quat(Eigen::AngleAxisd(angle, axis))).normalized();
  }
  return p;
}

}  // namespace

Vec3 seatForLegs(const Humanoid& h, const Pose& pose) {
  Vec3 hip = Vec3::Zero(), knee = Vec3::Zero(), ankle = Vec3::Zero();
  double thigh = 0, shin = 0;
  int root = -1;
  for (int j = 0; j < h.jointCount() && root < 0; ++j)
    if (h.parents[j] < 0) root = j;
  for (const char* side : {"l_", "r_"}) {
    const auto at = [&](const char* name) -> std::optional<Vec3> {
      const int j = resolveJoint(h, std::string(side) + name);
      if (j < 0) return std::nullopt;
      return effectorPosition(h, pose, jointCentre(h, j));
    };
    const auto a = at("hip"), b = at("knee"), c = at("talocrural");
    if (!a || !b || !c || root < 0) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    hip += 0.5 * *a, knee += 0.5 * *b, ankle += 0.5 * *c;
    thigh += 0.5 * (*a - *b).norm(), shin += 0.5 * (*b - *c).norm();
  }
  const BodyFrame body = bodyFrame(h, pose);
  const Vec3 seatedHip = ankle + (shin + 0.1 * thigh) * body.up - thigh * body.forward;
  return seatedHip + (effectorPosition(h, pose, jointCentre(h, root)) - hip);
}

SeatResult seatHumanoid(const Humanoid& h, Pose& pose, const SeatOptions& options) {
  SeatResult result;
  result.lower.message = result.hands.message = "the humanoid lacks a root, knee, ankle or wrist";
  int root = -1;
  for (int j = 0; j < h.jointCount() && root < 0; ++j)
    if (h.parents[j] < 0) root = j;
  const auto lAnkle = firstOf(h, {"l_talocrural"}), rAnkle = firstOf(h, {"r_talocrural"});
  const auto lFoot = firstOf(h, {"l_tarsometatarsal_2", "l_subtalar", "l_metatarsophalangeal_2"});
  const auto rFoot = firstOf(h, {"r_tarsometatarsal_2", "r_subtalar", "r_metatarsophalangeal_2"});
  const auto lKnee = firstOf(h, {"l_knee"}), rKnee = firstOf(h, {"r_knee"});
  const auto lHand = firstOf(h, {"l_radiocarpal"}), rHand = firstOf(h, {"r_radiocarpal"});
  if (root < 0 || !lAnkle || !rAnkle || !lKnee || !rKnee || !lHand || !rHand) return result;

  const IkModel model =
      makeIkModel(h, {.joints = {}, .rootRotation = true, .rootTranslation = true});
  std::vector<Task> tasks;
  for (const auto& e : {lAnkle, rAnkle, lFoot, rFoot})
    if (e) tasks.push_back(fixedPointTask(h, pose, *e, 1));
  const Effector rootCentre = jointCentre(h, root);
  const BodyFrame body = bodyFrame(h, pose);
  Vec3 seat = effectorPosition(h, pose, rootCentre) - options.back * body.forward;
  seat.y() = options.seatHeight;
  if (std::isnan(options.seatHeight)) seat = seatForLegs(h, pose);
  if (!seat.allFinite()) return result;
  tasks.push_back(positionTask(rootCentre, seat, 1));
  const Pose start = pose;

  IkData data = makeIkData(model);
  setPose(model, bentLegs(h, pose, body), data);
  result.lower = solve(model, tasks, data, options.solve);
  if (result.lower.status == IkStatus::InvalidInput) return result;

  // Stage 2: hold what stage 1 achieved (the root where it is now, the knees too), then hands.
  tasks.back() = fixedPointTask(h, data.pose, rootCentre, 1);
  for (const auto& k : {lKnee, rKnee}) tasks.push_back(fixedPointTask(h, data.pose, *k, 1));
  const Vec3 up = body.up;
  tasks.push_back(
      positionTask(*lHand, effectorPosition(h, data.pose, *lKnee) + options.handAboveKnee * up, 2));
  tasks.push_back(
      positionTask(*rHand, effectorPosition(h, data.pose, *rKnee) + options.handAboveKnee * up, 2));
  tasks.push_back(postureTask(start, 3, 0.1));
  result.hands = solve(model, tasks, data, options.solve);
  pose = data.pose;
  return result;
}

}  // namespace hanim::ik
