// The main window's pattern work: the Pattern menu, drafting a block from a measurement set,
// the pattern view beside the 3D viewport and its edits as commands.
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "main_window.hpp"
#include "measurements_panel.hpp"
#include "pattern_view.hpp"
#include "project_document.hpp"
#include "project_tree.hpp"
#include "properties_panel.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/pattern_export.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/grading.hpp"
#include "sartor/geom/seamly_measurements.hpp"

namespace sartor::gui {

void MainWindow::createPatternMenu() {
  QMenu* pattern = menuBar()->addMenu(tr("&Pattern"));
  QAction* draft = pattern->addAction(tr("&Draft a Block…"), this, &MainWindow::draftPatternDialog);
  draft->setShortcut(QKeySequence(QStringLiteral("Ctrl+D")));
  draft->setToolTip(tr("A bodice, sleeve, skirt or trousers block drafted from the selected body's measurements"));
  pattern->addAction(tr("&Grade a Size Run…"), this, &MainWindow::gradeDialog)
      ->setToolTip(tr("The shown block drafted in every size of a multisize table (.vst or a size table), drawn nested"));
  pattern->addAction(tr("&Import Pattern…"), this, &MainWindow::importPatternDialog);
  QAction* exportPattern = pattern->addAction(tr("&Export Pattern…"), this, &MainWindow::exportPatternDialog);
  exportPattern->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+E")));
  exportPattern->setToolTip(tr("The shown pattern for cutting: DXF-AAMA or DXF-ASTM, SVG, a tiled PDF at 1:1, or HP-GL for a plotter"));
  pattern->addSeparator();
  pattern->addAction(tr("&Hide Pattern View"), this, [this] {
    patternView_->hide();
    shownPattern_.clear();
  });
  connectPatternView();
}

void MainWindow::connectPatternView() {
  const auto refused = [this](const QString& title, const std::exception& e) {
    QMessageBox::warning(this, title, QString::fromStdString(e.what()));
    showPatternObject(shownPattern_, true);  // the handle back where it was
  };
  connect(patternView_, &PatternView::cornerMoved, this, [this, refused](const QString& piece, int corner, const Eigen::Vector2d& to) {
    if (shownPattern_.isEmpty()) return;
    try {
      document_->push(core::movePatternCorner(document_->project(), shownPattern_.toStdString(), piece.toStdString(), corner, to));
      statusBar()->showMessage(tr("Moved corner %1 of %2").arg(corner).arg(piece), 5000);
    } catch (const std::exception& e) {
      refused(tr("Cannot move the corner"), e);
    }
  });
  connect(properties_, &PropertiesPanel::draftingParameterRequested, this, [this](const QString& id, const QString& parameter, std::optional<double> value) {
    try {
      const core::ProjectObject& o = document_->project().at(id.toStdString());
      geom::pattern::DraftingOptions options = core::draftingOptionsOf(o.provenance.parameters);
      const std::string name = parameter.toStdString();
      if (name.rfind("ease_mm.", 0) == 0) {
        if (value) options.easeMm[name.substr(8)] = *value;
        else options.easeMm.erase(name.substr(8));
      } else if (value) {
        (name == "sleeve_cap_ease_mm" ? options.sleeveCapEaseMm : name == "seam_allowance_mm" ? options.seamAllowanceMm : options.hemAllowanceMm) = *value;
      }
      document_->push(core::setDraftingOptions(document_->project(), id.toStdString(), options));
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Cannot draft it so"), QString::fromStdString(e.what()));
      properties_->showObject(document_->project(), id);
    }
  });
  connect(patternView_, &PatternView::controlPointMoved, this,
          [this, refused](const QString& piece, int edge, int segment, int point, const Eigen::Vector2d& to) {
            if (shownPattern_.isEmpty()) return;
            try {
              document_->push(core::moveControlPoint(document_->project(), shownPattern_.toStdString(), piece.toStdString(), edge, segment, point, to));
              statusBar()->showMessage(tr("Reshaped edge %1 of %2").arg(edge).arg(piece), 5000);
            } catch (const std::exception& e) {
              refused(tr("Cannot reshape the curve"), e);
            }
          });
  connect(patternView_, &PatternView::notchMoved, this, [this, refused](const QString& piece, int notch, double positionMm) {
    if (shownPattern_.isEmpty()) return;
    try {
      document_->push(core::moveNotch(document_->project(), shownPattern_.toStdString(), piece.toStdString(), notch, positionMm));
      statusBar()->showMessage(tr("Moved notch %1 of %2 to %3 mm along its edge").arg(notch).arg(piece).arg(positionMm, 0, 'f', 1), 5000);
    } catch (const std::exception& e) {
      refused(tr("Cannot move the notch"), e);
    }
  });
}

void MainWindow::showPatternObject(const QString& id, bool keepView) {
  const core::ProjectObject* o = document_->project().find(id.toStdString());
  const core::Pattern* p = o ? o->as<core::Pattern>() : nullptr;
  if (!p || !p->pattern) {
    shownPattern_.clear();
    patternView_->showPattern(nullptr);
    patternView_->hide();
    return;
  }
  const bool same = keepView && shownPattern_ == id && patternView_->isVisible();
  shownPattern_ = id;
  if (!patternView_->isVisible()) {
    // Beside the 3D viewport, half the width each.
    patternView_->show();
    if (auto* views = qobject_cast<QSplitter*>(centralWidget())) views->setSizes({1, 1});
  }
  if (patternView_->pattern() != p->pattern.get()) patternView_->showPattern(p->pattern, same);
  if (!patternView_->seamDifferences().isEmpty()) {
    statusBar()->showMessage(tr("Seams whose sides differ: %1").arg(patternView_->seamDifferences().join(QStringLiteral("; "))), 8000);
  }
}

// Each format, its file filter and how it is written.
struct ExportChoice {
  const char* filter;
  core::PatternFormat format;
  geom::pattern::Paper paper;
  bool tiled;
};
constexpr ExportChoice kExportChoices[] = {
    {"DXF-AAMA for cutting-room CAD (*.dxf)", core::PatternFormat::DxfAama, geom::pattern::Paper::A4, true},
    {"DXF-ASTM D6673, with its grade rules (*.dxf)", core::PatternFormat::DxfAstm, geom::pattern::Paper::A4, true},
    {"PDF on A4 sheets at 1:1 (*.pdf)", core::PatternFormat::Pdf, geom::pattern::Paper::A4, true},
    {"PDF on Letter sheets at 1:1 (*.pdf)", core::PatternFormat::Pdf, geom::pattern::Paper::Letter, true},
    {"PDF for a large-format roll plotter (*.pdf)", core::PatternFormat::Pdf, geom::pattern::Paper::Roll, false},
    {"SVG at 1:1 (*.svg)", core::PatternFormat::Svg, geom::pattern::Paper::A4, true},
    {"HP-GL for a cutting plotter (*.plt)", core::PatternFormat::Plt, geom::pattern::Paper::A4, true},
};

bool MainWindow::exportPatternTo(const QString& path, int choice) {
  const core::ProjectObject* o = shownPattern_.isEmpty() ? nullptr : document_->project().find(shownPattern_.toStdString());
  try {
    if (!o) throw InvalidInput("no pattern is shown: select one in the project");
    const ExportChoice& c = kExportChoices[std::clamp(choice, 0, static_cast<int>(std::size(kExportChoices)) - 1)];
    core::PatternExportOptions options;
    options.print.paper = c.paper, options.print.tiled = c.tiled;
    // The size run shown, or the pattern's one size.
    const geom::pattern::GradedPattern graded =
        patternView_->graded() ? *patternView_->graded() : geom::pattern::singleSize(core::patternOf(*o), "base");
    const core::PatternExport written = core::exportPattern(graded, path.toStdString(), c.format, options);
    QString message = tr("Wrote %1").arg(path);
    if (written.pages > 0) message += tr(" (%1 pages at 1:1, %2 × %3; check the 10 cm test square)").arg(written.pages).arg(written.rows).arg(written.columns);
    if (written.files.size() > 1) message += tr(" and its grade rules %1").arg(QString::fromStdString(written.files[1].string()));
    statusBar()->showMessage(message, 10000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot export the pattern"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::exportPatternDialog() {
  if (shownPattern_.isEmpty()) {
    QMessageBox::information(this, tr("Export Pattern"), tr("Select a pattern in the project first."));
    return;
  }
  QStringList filters;
  for (const ExportChoice& c : kExportChoices) filters << tr(c.filter);
  QString chosen;
  const QString name = QString::fromStdString(document_->project().at(shownPattern_.toStdString()).name);
  const QString path = QFileDialog::getSaveFileName(this, tr("Export Pattern"), lastFolder() + QLatin1Char('/') + name, filters.join(QStringLiteral(";;")), &chosen);
  if (path.isEmpty()) return;
  rememberFolder(path);
  exportPatternTo(path, static_cast<int>(filters.indexOf(chosen)));
}

bool MainWindow::gradeShownPattern(const QString& table, const QString& range) {
  const core::ProjectObject* o = shownPattern_.isEmpty() ? nullptr : document_->project().find(shownPattern_.toStdString());
  try {
    if (!o) throw InvalidInput("no pattern is shown: select a drafted pattern in the project");
    const geom::pattern::Pattern& drafted = core::patternOf(*o);
    std::vector<geom::pattern::SizeMeasurements> run;
    std::string base;
    if (QFileInfo(table).suffix().toLower() == QLatin1String("json")) {
      run = geom::pattern::sizeRunFromJson(table.toStdString(), &base);
    } else {
      const QStringList parts = range.split(QLatin1Char(':'));
      bool ok = parts.size() == 2 || parts.size() == 3;
      const double from = ok ? parts[0].toDouble(&ok) : 0.0;
      const double to = ok ? parts[1].toDouble(&ok) : 0.0;
      const double step = ok && parts.size() == 3 ? parts[2].toDouble(&ok) : 2.0;
      if (!ok) throw InvalidInput("the sizes '" + range.toStdString() + "': give FROM:TO[:STEP] of the table's size labels, e.g. 36:50:2");
      run = geom::pattern::sizeRunFromVst(table.toStdString(), from, to, step);
      const auto size = geom::readVst(table.toStdString()).size;
      base = run.front().size;
      for (const auto& s : run) {
        if (size && std::abs(std::stod(s.size) - *size) < 1e-9) base = s.size;
      }
    }
    auto graded = std::make_shared<const geom::pattern::GradedPattern>(
        geom::pattern::gradeBlock(geom::pattern::draftedBlockOf(drafted), run, base, geom::pattern::draftingOptionsOf(drafted)));
    patternView_->showGraded(graded);
    statusBar()->showMessage(tr("Graded over %1 sizes, sample size %2: Pattern ▸ Export writes them all").arg(graded->sizes.size()).arg(QString::fromStdString(base)), 8000);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot grade the pattern"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::gradeDialog() {
  const QString table = QFileDialog::getOpenFileName(this, tr("Multisize Table"), lastFolder(), tr("Size tables (*.vst *.json);;All files (*)"));
  if (table.isEmpty()) return;
  rememberFolder(table);
  QString range;
  if (QFileInfo(table).suffix().toLower() != QLatin1String("json")) {
    bool ok = false;
    range = QInputDialog::getText(this, tr("Grade a Size Run"), tr("The sizes, FROM:TO:STEP in the table's size labels:"), QLineEdit::Normal,
                                  QStringLiteral("36:50:2"), &ok);
    if (!ok) return;
  }
  gradeShownPattern(table, range);
}

bool MainWindow::importPattern(const QString& path) {
  try {
    document_->push(core::importPattern(document_->project(), path.toStdString()));
    selectObject(QString::fromStdString(document_->project().objects().back().id));
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot import the pattern"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::importPatternDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import Pattern"), lastFolder(), tr("Patterns (*.json *.dxf);;All files (*)"));
  if (path.isEmpty()) return;
  rememberFolder(path);
  importPattern(path);
}

bool MainWindow::draftPattern(const QString& measurements, const QString& block) {
  const auto b = geom::pattern::parseBlock(block.toStdString());
  try {
    if (!b) throw InvalidInput("'" + block.toStdString() + "' is not a block: bodice, sleeve, skirt or trousers");
    document_->push(core::draftPattern(document_->project(), measurements.toStdString(), *b));
    const QString id = QString::fromStdString(document_->project().objects().back().id);
    selectObject(id);
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot draft the block"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::draftPatternDialog() {
  const core::Project& p = document_->project();
  // The measurements of the selection, or the newest set.
  QString set = measurementsPanel()->shownSet();
  if (set.isEmpty()) {
    const auto sets = p.ofKind(core::ObjectKind::MeasurementSet);
    if (!sets.empty()) set = QString::fromStdString(sets.back()->id);
  }
  if (set.isEmpty()) {
    QMessageBox::information(this, tr("Draft a Block"), tr("The project has no measurements to draft from: import or capture a body first."));
    return;
  }
  QStringList blocks;
  for (const geom::pattern::Block b : {geom::pattern::Block::Bodice, geom::pattern::Block::Sleeve, geom::pattern::Block::Skirt, geom::pattern::Block::Trousers}) {
    blocks << QString::fromUtf8(geom::pattern::toString(b).data());
  }
  bool ok = false;
  const QString block = QInputDialog::getItem(this, tr("Draft a Block"),
                                              tr("The block to draft from %1:").arg(QString::fromStdString(p.at(set.toStdString()).name)), blocks, 0, false, &ok);
  if (ok) draftPattern(set, block);
}

}  // namespace sartor::gui
