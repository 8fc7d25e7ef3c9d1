#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

enum class Sex { Female, Male };

/// One cross-section of the mannequin: a superellipse with different front and back depths,
/// in the plane across its part's axis. The few named numbers are what a fit adjusts.
/// For the trunk and the legs the plane is horizontal: `height` is its y, width runs along x
/// and depth along z (front = +z). For a limb with its own axis (arm, foot) `height` is the
/// distance along that axis from the limb's origin, width and depth its frame's axes.
struct MannequinSection {
  double height = 0.0;     ///< mm: y, or the distance along the limb axis
  double centreX = 0.0;    ///< mm, centre along the width axis
  double centreZ = 0.0;    ///< mm, centre along the depth axis
  double halfWidth = 0.0;  ///< mm, semi-axis along the width axis
  double halfDepth = 0.0;  ///< mm, mean of the front and back semi-depths
  /// Front semi-depth halfDepth·(1 + asymmetry), back halfDepth·(1 − asymmetry); in (−1, 1).
  double asymmetry = 0.0;
  /// 0 an ellipse; towards 1 a rounded rectangle (superellipse exponent 2 / (1 − squareness)).
  double squareness = 0.0;
  /// rad: the section turned about its width axis through its centre, its front lower (along
  /// the part's axis) than its back: the neck's base, high at the nape and low at the throat.
  double tilt = 0.0;
  /// mm: how much lower (along the part's axis) the section's sides lie than its middle, as
  /// (x/halfWidth)²: the neck's base, whose side neck points lie low in their fillets.
  double sag = 0.0;
  /// mm: how far two breasts stand forward of the section's front, at kBustAngle either side
  /// of the front (0: none). The section is then not convex; its girth is its hull's, the tape's.
  double bust = 0.0;
  /// mm: how far a kneecap stands forward of the section's front, one bump about the front
  /// (0: none). Like the bust, the section is then not convex and its girth is its hull's.
  double kneecap = 0.0;
  /// The body level the section stands for ("waist", "knee", "wrist"…), where it has one:
  /// what a fit to measurements steers. Empty for the sections between.
  std::string name;
};

/// A limb on the body's left (x > 0); the right one is its mirror image in x = 0.
/// Section k lies at origin + height·axis + centreX·widthAxis + centreZ·depthAxis.
struct MannequinLimb {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();       ///< unit, along which `height` runs
  Eigen::Vector3d widthAxis = Eigen::Vector3d::UnitX();  ///< unit, across the axis
  Eigen::Vector3d depthAxis = Eigen::Vector3d::UnitZ();  ///< unit, across both
  std::vector<MannequinSection> sections;                ///< in increasing height, at least 4
};

/// The whole parametric body, project frame (mm, Y up, facing +Z, X to the body's left),
/// A-pose. Each part is lofted through its sections; the parts are joined into one mesh.
struct MannequinParameters {
  Sex sex = Sex::Female;
  double stature = 0.0;                    ///< mm: the built mesh is scaled in y to exactly this
  std::vector<MannequinSection> trunk;     ///< crotch to crown (trunk, neck and head), horizontal
  MannequinLimb leg;                       ///< ankle to above the crotch, horizontal sections
  MannequinLimb foot;                      ///< heel to toe along +z; depth runs up (+y)
  MannequinLimb arm;                       ///< inside the shoulder to the fingertips (a mitt hand)
  /// The survey measurements the defaults were made from (column name → mm), for reports.
  std::map<std::string, double> sourceMeasurements;
};

/// The directory of the resource files: the environment's SARTOR_RESOURCES where it is set,
/// else the one compiled into the library (SARTOR_RESOURCES_DIR, the source tree's
/// resources/). Callers that install elsewhere may also pass their own.
[[nodiscard]] std::filesystem::path defaultResourcesDir();

/// The default mannequin of a sex, from the survey medians in
/// resourcesDir/mannequin/{female,male}.json (ANSUR II, see the files' "source"); section
/// widths and depths from the survey's breadths and depths, the squareness solved so that
/// each section's girth is the survey's. Throws sartor::FileError naming the file when it is
/// missing or malformed.
[[nodiscard]] MannequinParameters defaultMannequin(Sex sex, const std::filesystem::path& resourcesDir = defaultResourcesDir());

/// The survey medians of a sex as stored in resourcesDir/mannequin/{female,male}.json:
/// survey column name → mm. Throws sartor::FileError as defaultMannequin does.
[[nodiscard]] std::map<std::string, double> surveyTable(Sex sex, const std::filesystem::path& resourcesDir = defaultResourcesDir());

/// The mannequin that the default proportion rules make of a table of survey measurements
/// (column names as in the resource files). stature, crotchheight, buttockheight,
/// waist_height_iso, cervicaleheight, kneeheightmidpatella, the trunk, neck, leg and wrist
/// girths and biacromialbreadth are required (sartor::FileError naming the first missing);
/// the others are estimated from the female medians' proportions.
[[nodiscard]] MannequinParameters mannequinFromSurveyTable(Sex sex, const std::map<std::string, double>& table);

/// Turns the arms out from the body (A-pose a little wider) until, from the elbow down, they
/// are at least `gap` mm from the trunk and the legs beside them: a hand against the thigh
/// joins the two in the body's sections, and the arm is no longer found.
void keepArmsApart(MannequinParameters& parameters, double gap = 40.0);

/// The same body scaled uniformly to another stature (mm).
[[nodiscard]] MannequinParameters scaledToStature(const MannequinParameters& parameters, double stature);

/// The points of a section in its own plane (width, depth), n of them, counter-clockwise
/// from +width; all sections start and turn alike so that lofts correspond.
[[nodiscard]] Eigen::MatrixX2d sectionOutline(const MannequinSection& section, int n);

/// The girth of a section: the perimeter of its outline's convex hull (mm), as a tape takes it.
[[nodiscard]] double sectionGirth(const MannequinSection& section);

/// The mannequin as one watertight, manifold, outward-oriented triangle mesh: every part
/// lofted (NURBS skinning through its sections), tessellated within chordalTolerance (mm),
/// capped, and joined by a boolean union. Soles at y = 0, crown at y = stature. With
/// maxEdgeLength > 0 (mm), no edge of the lofts' grids is longer (denser, more even triangles).
/// Throws sartor::InvalidInput for parameters that give a self-intersecting part.
/// Cost: about a second.
[[nodiscard]] TriangleMesh buildMannequin(const MannequinParameters& parameters, double chordalTolerance = 0.5, double maxEdgeLength = 0.0);

}  // namespace sartor::geom
