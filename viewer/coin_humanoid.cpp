#include "viewer/coin_humanoid.h"

#include <Inventor/SbViewportRegion.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinate.h>
#include <Inventor/VRMLnodes/SoVRMLNormal.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMatrixTransform.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <filesystem>

#include "viewer/offscreen.h"
#include "viewer/scene_geometry.h"

namespace hanim::viewer {

struct CoinHumanoid::Conversion : GeometryConversion {};

namespace {

SbMatrix toSb(const Affine& a) {
  const Eigen::Matrix4d& m = a.matrix();
  SbMatrix out;  // Coin multiplies row vectors: its matrix is our transpose
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = static_cast<float>(m(r, c));
  return out;
}

SbVec3f toSb(const Vec3& v) {
  return SbVec3f(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

const std::vector<parser::NodePtr>* childNodes(const parser::Node& n, std::string_view field) {
  const parser::Field* f = n.field(field);
  return f && !f->value.nodes.empty() ? &f->value.nodes : nullptr;
}

SoMaterial* overlayMaterial(float r, float g, float b) {
  auto* m = new SoMaterial;
  m->diffuseColor.setValue(r, g, b);
  m->emissiveColor.setValue(r * 0.3f, g * 0.3f, b * 0.3f);
  return m;
}

// A Viewpoint node's fields, placed through `world` (rotation part only for the orientation).
ViewpointCandidate viewpointFrom(const parser::Node& n, const Affine& world) {
  ViewpointCandidate v;
  v.def = n.def;
  if (const parser::Field* f = n.field("description"); f && !f->value.strings.empty())
    v.description = f->value.strings.front();
  Vec3 position(0, 0, 10);
  Quat orientation = Quat::Identity();
  if (const parser::Field* f = n.field("position"); f && f->value.numbers.size() >= 3)
    position = Vec3(f->value.numbers[0], f->value.numbers[1], f->value.numbers[2]);
  if (const parser::Field* f = n.field("orientation"); f && f->value.numbers.size() >= 4) {
    const auto& o = f->value.numbers;
    orientation = quaternionFromAxisAngle(o[0], o[1], o[2], o[3]);
  }
  if (const parser::Field* f = n.field("fieldOfView"); f && !f->value.numbers.empty())
    v.fieldOfView = static_cast<float>(f->value.numbers[0]);
  v.position = toSb(Vec3(world * position));
  const Quat r = (Quat(world.rotation()) * orientation).normalized();  // scale removed
  v.orientation = SbRotation(static_cast<float>(r.x()), static_cast<float>(r.y()),
                             static_cast<float>(r.z()), static_cast<float>(r.w()));
  return v;
}

}  // namespace

std::string coinName(const std::string& name, const std::string& fallback) {
  std::string out = name.empty() ? fallback : name;
  for (char& c : out)
    if (static_cast<unsigned char>(c) <= ' ' ||
        std::string_view(".+'\"\\{}").find(c) != std::string_view::npos)
      c = '_';
  if (!out.empty() && out[0] >= '0' && out[0] <= '9') out.insert(out.begin(), '_');
  return out;
}

CoinHumanoid::CoinHumanoid(const Humanoid& humanoid, const parser::Scene& scene)
    : humanoid_(humanoid), conversion_(new Conversion) {
  initCoinOffscreen();  // SoDB and the node classes; harmless when a window initialised them
  const Pose rest = restPose(humanoid_);
  computeGlobals(humanoid_, rest, globals_);
  build(scene);
  buildOverlay();
  collectViewpoints(scene);
  update(rest);
}

CoinHumanoid::~CoinHumanoid() {
  root_->unref();
  delete conversion_;
}

void CoinHumanoid::build(const parser::Scene& scene) {
  Conversion& conv = *conversion_;
  conv.baseDirectory = scene.sourcePath.empty() || scene.sourcePath == "-"
                           ? std::string(".")
                           : std::filesystem::path(scene.sourcePath).parent_path().string();
  root_ = new SoSeparator;
  root_->ref();
  root_->setName(coinName(humanoid_.name, "humanoid").c_str());
  geometry_ = new SoSeparator;
  geometry_->setName("geometry");
  root_->addChild(geometry_);

  const int n = humanoid_.jointCount();
  jointTransforms_.resize(n);
  jointSeparators_.resize(n);
  // Segments and sites by joint, so each joint's separator holds all that moves with it.
  std::vector<std::vector<int>> segmentsOf(n), sitesOf(n);
  for (int s = 0; s < static_cast<int>(humanoid_.segments.size()); ++s)
    if (humanoid_.segments[s].joint >= 0) segmentsOf[humanoid_.segments[s].joint].push_back(s);
  std::vector<int> humanoidSites;
  for (int s = 0; s < static_cast<int>(humanoid_.sites.size()); ++s)
    (humanoid_.sites[s].joint >= 0 ? sitesOf[humanoid_.sites[s].joint] : humanoidSites)
        .push_back(s);

  auto placed = [&](const parser::NodePtr& node, const Affine& offset) -> SoSeparator* {
    if (!node) return nullptr;
    const std::vector<parser::NodePtr>* kids = childNodes(*node, "children");
    if (!kids) return nullptr;
    SoNode* drawn = convertNodes(*kids, conv);
    if (!drawn) return nullptr;
    auto* sep = new SoSeparator;
    if (!offset.matrix().isIdentity()) {
      auto* m = new SoMatrixTransform;
      m->matrix = toSb(offset);
      sep->addChild(m);
    }
    sep->addChild(drawn);
    return sep;
  };
  auto siteMatrix = [&](int s) {
    const Site& site = humanoid_.sites[s];
    return Affine(site.offset * x3dTransform(site.local));
  };

  for (int j = 0; j < n; ++j) {
    const Joint& joint = humanoid_.joints[j];
    const std::string name =
        coinName(joint.name.empty() ? joint.def : joint.name, "joint_" + std::to_string(j));
    auto* sep = new SoSeparator;
    sep->setName(name.c_str());
    auto* transform = new SoMatrixTransform;
    transform->setName(name.c_str());
    sep->addChild(transform);
    jointSeparators_[j] = sep;
    jointTransforms_[j] = transform;
    // The joint's own non-H-Anim children (geometry straight under a joint, as some files do).
    if (joint.origin.node)
      if (const auto* kids = childNodes(*joint.origin.node, "children"))
        if (SoNode* drawn = convertNodes(*kids, conv)) sep->addChild(drawn);
    for (int s : segmentsOf[j]) {
      const Segment& segment = humanoid_.segments[s];
      if (SoSeparator* g = placed(segment.origin.node, segment.offset)) {
        g->setName(coinName(segment.name.empty() ? segment.def : segment.name, "segment").c_str());
        sep->addChild(g);
      }
    }
    for (int s : sitesOf[j])
      if (SoSeparator* g = placed(humanoid_.sites[s].origin.node, siteMatrix(s))) sep->addChild(g);
    geometry_->addChild(sep);
  }
  humanoidTransform_ = new SoMatrixTransform;
  auto* humanoidSep = new SoSeparator;
  humanoidSep->ref();  // freed below when no site needs it
  humanoidSep->addChild(humanoidTransform_);
  for (int s : humanoidSites)
    if (SoSeparator* g = placed(humanoid_.sites[s].origin.node, siteMatrix(s)))
      humanoidSep->addChild(g);
  if (humanoidSep->getNumChildren() > 1)
    geometry_->addChild(humanoidSep);
  else
    humanoidTransform_ = nullptr;
  humanoidSep->unref();
  stats_.segmentShapes = conv.shapes;

  // The skin is authored in humanoid space and drawn under the Humanoid's transform.
  if (SoNode* skin = convertNodes(humanoid_.skin, conv)) {
    auto* skinSep = new SoSeparator;
    skinSep->setName("skin");
    skinTransform_ = new SoMatrixTransform;
    skinSep->addChild(skinTransform_);
    skinSep->addChild(skin);
    geometry_->addChild(skinSep);
    if (humanoid_.skinCoord)
      if (auto it = conv.coordinates.find(humanoid_.skinCoord.get()); it != conv.coordinates.end())
        skinCoordinate_ = it->second;
    if (humanoid_.skinNormal)
      if (auto it = conv.converted.find(humanoid_.skinNormal.get());
          it != conv.converted.end() && it->second &&
          it->second->isOfType(SoVRMLNormal::getClassTypeId()))
        skinNormal_ = static_cast<SoVRMLNormal*>(it->second);
    bindSkinMesh(scene.sourcePath);
  }
  stats_.skinShapes = conv.shapes - stats_.segmentShapes;
  stats_.texturesLoaded = conv.texturesLoaded;
  stats_.missingTextures = conv.missingTextures;
  stats_.skippedTypes = conv.skippedTypes;
}

void CoinHumanoid::buildOverlay() {
  overlaySwitch_ = new SoSwitch;
  overlaySwitch_->setName("overlay");
  overlay_ = new SoSeparator;
  overlaySwitch_->addChild(overlay_);
  root_->addChild(overlaySwitch_);
  setSkeletonVisible(!hasGeometry());

  // Marker size from the figure's size at rest, so tiny (scaled) and huge models both read.
  SbBox3f centres;
  for (const Vec3& c : globals_.worldCenters) centres.extendBy(toSb(c));
  float size = 0.0f;
  if (!centres.isEmpty()) {
    float dx, dy, dz;
    centres.getSize(dx, dy, dz);
    size = std::max({dx, dy, dz});
  }
  markerRadius_ = size > 0.0f ? 0.012f * size : 0.01f;

  const int n = humanoid_.jointCount();
  auto* bones = new SoSeparator;
  bones->addChild(overlayMaterial(0.55f, 0.75f, 0.95f));
  boneTransforms_.assign(n, nullptr);
  boneSwitches_.assign(n, nullptr);
  for (int j = 0; j < n; ++j) {
    if (humanoid_.parents[j] < 0) continue;
    auto* sw = new SoSwitch;
    auto* sep = new SoSeparator;
    auto* m = new SoMatrixTransform;
    sep->addChild(m);
    sep->addChild(new SoCylinder);  // radius 1, height 2 along Y: scaled per bone
    sw->addChild(sep);
    bones->addChild(sw);
    boneTransforms_[j] = m;
    boneSwitches_[j] = sw;
  }
  overlay_->addChild(bones);

  auto* joints = new SoSeparator;
  joints->addChild(overlayMaterial(1.0f, 0.8f, 0.2f));
  // The shared marker shapes are held by a ref of their own while the loops run: with no joint
  // or no site they would have no parent and leak.
  auto* sphere = new SoSphere;
  sphere->ref();
  sphere->radius = markerRadius_;
  for (int j = 0; j < n; ++j) {
    auto* sep = new SoSeparator;
    auto* t = new SoTranslation;
    sep->addChild(t);
    sep->addChild(sphere);
    joints->addChild(sep);
    jointMarkers_.push_back(t);
  }
  sphere->unref();
  overlay_->addChild(joints);

  auto* sites = new SoSeparator;
  sites->addChild(overlayMaterial(0.3f, 0.9f, 0.4f));
  auto* cube = new SoCube;
  cube->ref();
  cube->width = cube->height = cube->depth = markerRadius_ * 1.2f;
  for (std::size_t s = 0; s < humanoid_.sites.size(); ++s) {
    auto* sep = new SoSeparator;
    auto* t = new SoTranslation;
    sep->addChild(t);
    sep->addChild(cube);
    sites->addChild(sep);
    siteMarkers_.push_back(t);
  }
  cube->unref();
  overlay_->addChild(sites);
}

void CoinHumanoid::collectViewpoints(const parser::Scene& scene) {
  const parser::Node* humanoidNode = humanoid_.origin.node.get();
  auto addHumanoidViewpoints = [&] {
    for (const parser::NodePtr& v : humanoid_.viewpoints) {
      if (!v) continue;
      if (v->type == "Viewpoint") {
        viewpoints_.push_back(viewpointFrom(*v, globals_.humanoidToWorld));
        continue;
      }
      for (std::size_t s = 0; s < humanoid_.sites.size(); ++s) {
        const Site& site = humanoid_.sites[s];
        if (site.origin.node != v) continue;
        Affine m = site.offset * x3dTransform(site.local);
        if (site.joint >= 0) m = globals_.joints[site.joint] * m;
        if (const auto* kids = childNodes(*v, "children"))
          for (const parser::NodePtr& k : *kids)
            if (k && k->type == "Viewpoint")
              viewpoints_.push_back(viewpointFrom(*k, globals_.humanoidToWorld * m));
      }
    }
  };
  // Top-level Viewpoints under plain Transforms and groups, in file order; the humanoid's own
  // where the walk meets the humanoid.
  auto walk = [&](auto& self, const parser::NodePtr& n, const Affine& m) -> void {
    if (!n) return;
    if (n.get() == humanoidNode) {
      addHumanoidViewpoints();
      return;
    }
    if (hanimKind(*n) != HAnimKind::None) return;
    if (n->type == "Viewpoint") {
      viewpoints_.push_back(viewpointFrom(*n, m));
      return;
    }
    Affine inner = m;
    if (n->type == "Transform") {
      TransformFields f;
      auto vec = [&](const char* name, Vec3& out) {
        if (const parser::Field* fl = n->field(name); fl && fl->value.numbers.size() >= 3)
          out = Vec3(fl->value.numbers[0], fl->value.numbers[1], fl->value.numbers[2]);
      };
      auto rot = [&](const char* name, Quat& out) {
        if (const parser::Field* fl = n->field(name); fl && fl->value.numbers.size() >= 4) {
          const auto& o = fl->value.numbers;
          out = quaternionFromAxisAngle(o[0], o[1], o[2], o[3]);
        }
      };
      vec("translation", f.translation);
      vec("scale", f.scale);
      vec("center", f.center);
      rot("rotation", f.rotation);
      rot("scaleOrientation", f.scaleOrientation);
      inner = m * x3dTransform(f);
    } else if (n->proto == nullptr && n->type != "Group" && n->type != "Anchor" &&
               n->type != "Collision" && n->type != "Switch" && n->type != "StaticGroup") {
      return;
    }
    for (const char* field : {"children", "choice"})
      if (const auto* kids = childNodes(*n, field))
        for (const parser::NodePtr& k : *kids) self(self, k, inner);
  };
  for (const parser::NodePtr& n : scene.rootNodes()) walk(walk, n, Affine::Identity());
  if (viewpoints_.empty()) addHumanoidViewpoints();  // humanoid not reached from the roots
}

bool CoinHumanoid::update(const Pose& pose) {
  if (!computeGlobals(humanoid_, pose, globals_)) return false;
  const int n = humanoid_.jointCount();
  for (int j = 0; j < n; ++j) jointTransforms_[j]->matrix = toSb(globals_.world[j]);
  const SbMatrix humanoidMatrix = toSb(globals_.humanoidToWorld);
  if (humanoidTransform_) humanoidTransform_->matrix = humanoidMatrix;
  if (skinTransform_) skinTransform_->matrix = humanoidMatrix;

  for (int j = 0; j < n; ++j) {
    const SbVec3f c = toSb(globals_.worldCenters[j]);
    static_cast<SoTranslation*>(jointMarkers_[j])->translation = c;
    const int p = humanoid_.parents[j];
    if (p < 0) continue;
    const SbVec3f from = toSb(globals_.worldCenters[p]);
    SbVec3f axis = c - from;
    const float length = axis.length();
    if (length < 1e-6f) {
      boneSwitches_[j]->whichChild = SO_SWITCH_NONE;
      continue;
    }
    boneSwitches_[j]->whichChild = SO_SWITCH_ALL;
    const float radius = markerRadius_ * 0.35f;
    SbMatrix bone;
    bone.setTransform((from + c) * 0.5f, SbRotation(SbVec3f(0, 1, 0), axis / length),
                      SbVec3f(radius, length * 0.5f, radius));
    static_cast<SoMatrixTransform*>(boneTransforms_[j])->matrix = bone;
  }
  for (std::size_t s = 0; s < siteMarkers_.size(); ++s)
    static_cast<SoTranslation*>(siteMarkers_[s])->translation = toSb(globals_.worldSites[s]);
  updateSkin();
  return true;
}

void CoinHumanoid::bindSkinMesh(const std::string& file) {
  if (!skinCoordinate_) return;  // no skin drawn, or its Coordinate is not the skinCoord
  skinRestPoints_ = skinCoordPoints(humanoid_);
  Result<SkinBinding> bound = bindSkin(humanoid_, static_cast<int>(skinRestPoints_.size()), file);
  for (const parser::Diagnostic& d : bound.diagnostics.all())
    skinWarnings_.push_back("skin: " + d.message);
  if (!bound.ok() || (bound.value.influenceCount() == 0 && bound.value.displacements.empty())) {
    skinRestPoints_.clear();  // nothing moves the skin: it stays as the file draws it
    return;
  }
  skinBinding_ = std::move(bound.value);
  resizeSkinMatrices(skinBinding_, skinMatrices_);
  skinPoints_.resize(skinRestPoints_.size());
  if (skinNormal_) {
    skinRestNormals_ = skinNormalVectors(humanoid_);
    if (skinRestNormals_.size() == skinRestPoints_.size())
      skinNormals_.resize(skinRestNormals_.size());
    else
      skinRestNormals_.clear();  // normals per face or per index: Coin keeps the file's
  }
  stats_.skinVertices = static_cast<int>(skinRestPoints_.size());
}

void CoinHumanoid::updateSkin() {
  if (skinRestPoints_.empty()) return;
  const bool normals = !skinRestNormals_.empty();
  if (!computeSkinMatrices(skinBinding_, globals_.joints, skinMatrices_, normals) ||
      !skinPoints(skinBinding_, skinMatrices_, skinRestPoints_, skinPoints_))
    return;
  auto write = [](SoMFVec3f& field, const std::vector<Vec3>& values) {
    field.setNum(static_cast<int>(values.size()));
    SbVec3f* dst = field.startEditing();
    for (std::size_t i = 0; i < values.size(); ++i) dst[i] = toSb(values[i]);
    field.finishEditing();  // notifies: Coin regenerates the normals it computes itself
  };
  write(skinCoordinate_->point, skinPoints_);
  if (normals && skinNormals(skinBinding_, skinMatrices_, skinRestNormals_, skinNormals_))
    write(skinNormal_->vector, skinNormals_);
}

void CoinHumanoid::setSkeletonVisible(bool visible) {
  overlaySwitch_->whichChild = visible ? 0 : SO_SWITCH_NONE;
}

bool CoinHumanoid::skeletonVisible() const { return overlaySwitch_->whichChild.getValue() == 0; }

int CoinHumanoid::jointOfNode(const SoNode* node) const {
  for (int j = 0; j < static_cast<int>(jointSeparators_.size()); ++j)
    if (jointSeparators_[j] == node || jointTransforms_[j] == node) return j;
  return -1;
}

std::vector<std::string> CoinHumanoid::warnings() const {
  std::vector<std::string> out;
  auto join = [](const std::vector<std::string>& items) {
    std::string s;
    for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
    return s;
  };
  if (!stats_.missingTextures.empty())
    out.push_back("textures not drawn (not found next to the file, or not PNG or JPEG): " +
                  join(stats_.missingTextures));
  if (!stats_.skippedTypes.empty())
    out.push_back("node types not drawn: " + join(stats_.skippedTypes));
  out.insert(out.end(), skinWarnings_.begin(), skinWarnings_.end());
  return out;
}

SbBox3f CoinHumanoid::boundingBox() const {
  // Coin's box of a group of differently rotated children is the box of an oriented box and
  // grows well past the geometry; the union of each joint's (and the skin's) box stays tight.
  SbBox3f box;
  SoGetBoundingBoxAction action(SbViewportRegion(640, 480));
  for (int i = 0; i < geometry_->getNumChildren(); ++i) {
    action.apply(geometry_->getChild(i));
    box.extendBy(action.getBoundingBox());
  }
  if (skeletonVisible()) {
    const SbVec3f r(markerRadius_, markerRadius_, markerRadius_);
    for (const Vec3& c : globals_.worldCenters) {
      box.extendBy(toSb(c) - r);
      box.extendBy(toSb(c) + r);
    }
    for (const Vec3& c : globals_.worldSites) {
      box.extendBy(toSb(c) - r);
      box.extendBy(toSb(c) + r);
    }
  }
  return box;
}

}  // namespace hanim::viewer
