#include "viewer/humanoid_window.h"

#include <Inventor/Qt/SoQt.h>
#include <Inventor/nodes/SoSeparator.h>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QWidget>
#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>

#include "viewer/coin_humanoid.h"
#include "viewer/detail/capturing_viewer.h"
#include "viewer/joint_dofs.h"
#include "viewer/png_file.h"
#include "viewer/pose_json.h"

namespace hanim::viewer {
namespace {

constexpr const char* kAxisNames[3] = {"F (X)", "T (Y)", "P (Z)"};

// The panel and the pose it edits. Qt widgets are owned by their parents.
struct Session {
  const Humanoid* humanoid = nullptr;
  Pose pose;
  CoinHumanoid* coin = nullptr;
  detail::CapturingViewer* viewer = nullptr;
  QTreeWidget* tree = nullptr;
  QLabel* jointLabel = nullptr;
  std::array<QSlider*, 3> sliders{};
  std::array<QLabel*, 3> values{};
  std::vector<QTreeWidgetItem*> items;
  int selected = -1;

  void select(int joint) {
    selected = joint;
    const bool any = joint >= 0;
    const Joint* j = any ? &humanoid->joints[joint] : nullptr;
    jointLabel->setText(any ? QString::fromStdString(
                                  j->name + (j->standardName.empty() || j->standardName == j->name
                                                 ? ""
                                                 : "  (" + j->standardName + ")"))
                            : QString("no joint selected"));
    const auto ranges = any ? dofRanges(*j) : std::array<DofRange, 3>{};
    const auto angles = any ? dofAngles(*j, pose.rotation[joint]) : std::array<double, 3>{};
    for (int k = 0; k < 3; ++k) {
      QSlider* s = sliders[k];
      s->blockSignals(true);
      s->setRange(static_cast<int>(std::floor(ranges[k].lower)),
                  static_cast<int>(std::ceil(ranges[k].upper)));
      s->setValue(static_cast<int>(std::lround(angles[k])));
      s->setEnabled(any && !ranges[k].locked);
      s->blockSignals(false);
      values[k]->setText(any ? QString("%1°").arg(s->value()) : QString("-"));
    }
  }

  void slidersMoved() {
    if (selected < 0) return;
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k) {
      d[k] = sliders[k]->value();
      values[k]->setText(QString("%1°").arg(sliders[k]->value()));
    }
    pose.rotation[selected] = rotationFromDofs(humanoid->joints[selected], d);
    coin->update(pose);  // field changes schedule the redraw
  }

  bool savePose(const std::string& path, std::string& error) {
    std::ofstream out(path, std::ios::binary);
    if (!(out << poseToJson(*humanoid, pose))) {
      error = path + ": cannot write";
      return false;
    }
    return true;
  }

  QWidget* buildPanel(QWidget* parent) {
    auto* panel = new QWidget(parent);
    auto* layout = new QVBoxLayout(panel);
    tree = new QTreeWidget(panel);
    tree->setColumnCount(2);
    tree->setHeaderLabels({"joint", "standard name"});
    items.resize(humanoid->joints.size());
    for (int j = 0; j < humanoid->jointCount(); ++j) {
      const Joint& joint = humanoid->joints[j];
      const int p = humanoid->parents[j];
      auto* item = p >= 0 ? new QTreeWidgetItem(items[p]) : new QTreeWidgetItem(tree);
      item->setText(0, QString::fromStdString(joint.name.empty() ? joint.def : joint.name));
      item->setText(1, QString::fromStdString(joint.standardName));
      item->setData(0, Qt::UserRole, j);
      items[j] = item;
    }
    tree->expandAll();
    tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(tree, 1);
    jointLabel = new QLabel(panel);
    layout->addWidget(jointLabel);
    for (int k = 0; k < 3; ++k) {
      auto* row = new QHBoxLayout;
      row->addWidget(new QLabel(kAxisNames[k], panel));
      sliders[k] = new QSlider(Qt::Horizontal, panel);
      row->addWidget(sliders[k], 1);
      values[k] = new QLabel("-", panel);
      values[k]->setMinimumWidth(48);
      row->addWidget(values[k]);
      layout->addLayout(row);
      QObject::connect(sliders[k], &QSlider::valueChanged, [this](int) { slidersMoved(); });
    }
    auto* save = new QPushButton("Save pose…", panel);
    layout->addWidget(save);
    QObject::connect(save, &QPushButton::clicked, [this, panel] {
      const QString path =
          QFileDialog::getSaveFileName(panel, "Save pose", "pose.json", "Pose (*.json)");
      std::string error;
      if (!path.isEmpty() && !savePose(path.toStdString(), error))
        jointLabel->setText(QString::fromStdString(error));
    });
    QObject::connect(tree, &QTreeWidget::currentItemChanged, [this](QTreeWidgetItem* item) {
      select(item ? item->data(0, Qt::UserRole).toInt() : -1);
    });
    select(-1);
    return panel;
  }
};

// Runs the test script's lines one by one on the event loop.
struct ScriptRunner {
  Session* session = nullptr;
  std::deque<std::string> lines;
  std::string error;
  int lineNumber = 0;
  std::string path;

  void next() {
    while (!lines.empty()) {
      std::string line = lines.front();
      lines.pop_front();
      ++lineNumber;
      std::istringstream in(line);
      std::string command;
      in >> command;
      if (command.empty() || command[0] == '#') continue;
      auto fail = [&](const std::string& message) {
        error = path + ":" + std::to_string(lineNumber) + ": error: " + message;
        SoQt::exitMainLoop();
      };
      if (command == "select") {
        std::string name;
        std::getline(in >> std::ws, name);
        const int j = session->humanoid->findJoint(name);
        if (j < 0) return fail("no joint named '" + name + "'");
        session->tree->setCurrentItem(session->items[j]);
      } else if (command == "set") {
        std::string axis;
        double degrees = 0;
        if (!(in >> axis >> degrees) || axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z')
          return fail("expected 'set x|y|z DEGREES'");
        if (session->selected < 0) return fail("'set' before 'select'");
        QSlider* s = session->sliders[axis[0] - 'x'];
        if (!s->isEnabled()) return fail("that axis is locked for this joint");
        s->setValue(static_cast<int>(std::lround(degrees)));
      } else if (command == "wait") {
        int ms = 0;
        if (!(in >> ms) || ms < 0) return fail("expected 'wait MS'");
        QTimer::singleShot(ms, [this] { next(); });
        return;
      } else if (command == "screenshot") {
        std::string out;
        std::getline(in >> std::ws, out);
        session->viewer->captureNextFrame = true;
        session->viewer->render();  // draws now, synchronously
        if (session->viewer->captured.empty()) return fail("no frame was captured");
        if (std::string e = writePng(session->viewer->captured, out); !e.empty()) return fail(e);
        session->viewer->captured = Image();
      } else if (command == "save") {
        std::string out, e;
        std::getline(in >> std::ws, out);
        if (!session->savePose(out, e)) return fail(e);
      } else if (command == "quit") {
        SoQt::exitMainLoop();
        return;
      } else {
        return fail("unknown command '" + command + "'");
      }
    }
    SoQt::exitMainLoop();  // the script ended without quit
  }
};

}  // namespace

int runHumanoidWindow(const Humanoid& humanoid, const parser::Scene& scene, const Pose& pose,
                      const HumanoidWindowOptions& options, std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return 1;
  };
  if (!detail::haveDisplay())
    return fail("hanim view: no X display (DISPLAY is unset); run under Xvfb or use hanim render");
  static bool started = false;
  if (started) return fail("runHumanoidWindow: only one window per process");
  started = true;

  ScriptRunner script;
  if (!options.testScript.empty()) {
    std::ifstream in(options.testScript);
    if (!in) return fail(options.testScript + ": cannot open the test script");
    for (std::string line; std::getline(in, line);) script.lines.push_back(line);
    script.path = options.testScript;
  }

  QWidget* mainWindow = SoQt::init(options.title.c_str());
  if (!mainWindow) return fail("runHumanoidWindow: SoQt::init failed");
  CoinHumanoid coin(humanoid, scene);
  if (options.skeleton) coin.setSkeletonVisible(true);
  Session session;
  session.humanoid = &humanoid;
  session.pose = pose.jointCount() == humanoid.jointCount() ? pose : restPose(humanoid);
  session.coin = &coin;
  coin.update(session.pose);

  auto* layout = new QHBoxLayout(mainWindow);
  auto* viewArea = new QWidget(mainWindow);
  viewArea->setMinimumSize(options.width, options.height);
  layout->addWidget(viewArea, 1);
  layout->addWidget(session.buildPanel(mainWindow));
  auto* viewer = new detail::CapturingViewer(viewArea);
  session.viewer = viewer;
  viewer->setBackgroundColor(
      SbColor(options.background.r, options.background.g, options.background.b));
  viewer->setSize(SbVec2s(static_cast<short>(options.width), static_cast<short>(options.height)));
  viewer->setTitle(options.title.c_str());
  // As in window.cpp: show first, then set the scene and fit (fitting a 0-sized viewport left
  // the view black).
  viewer->show();
  SoQt::show(mainWindow);
  viewer->setSceneGraph(coin.root());
  viewer->viewAll();

  script.session = &session;
  if (!options.testScript.empty()) QTimer::singleShot(300, [&script] { script.next(); });
  SoQt::mainLoop();

  viewer->setSceneGraph(nullptr);
  delete viewer;
  if (!script.error.empty()) return fail(script.error);
  if (error) error->clear();
  return 0;
}

}  // namespace hanim::viewer
