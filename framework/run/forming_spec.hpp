// The description of one quasi-static or explicit forming run of a 2D finite-strain J2 body
// (framework/run/forming_run): the method, the material, the prescribed motions and rigid
// tools, the stepping, the output and the R-adaptivity. Units are the scene's (the forging
// scenes use mm, N, MPa). A plain value type: the apps fill it from their scene sections.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/assembly/explicit_dynamics.hpp"
#include "framework/assembly/finite_strain_solid.hpp"
#include "framework/assembly/quasi_static.hpp"
#include "framework/contact/rigid_tool.hpp"
#include "framework/materials/finite_strain_j2.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

struct FormingTool {
  std::shared_ptr<const RigidTool<2>> tool;
  std::vector<std::string> boundaries;  ///< boundary groups of the body that may touch it
  double penalty = 0.0;                 ///< ε [force / length³]
  double friction = 0.0;                ///< Coulomb μ (2D)
};

/// R-adaptivity as LS-DYNA means it: every n steps, or when a point's principal stretch ratio
/// since the last discretisation exceeds a bound, the deformed body is re-discretised (its
/// current boundary meshed anew by the CGAL mesher at the target spacing, the method's
/// approximation and integration rebuilt on it) and the history of the integration points is
/// carried over by an MLS fit in the current configuration (adaptivity/remesh/forming_remesh,
/// adaptivity/transfer/history_transfer); the new reference is the current configuration. Prescribed motions must be
/// translations (independent of X): they continue as increments from the re-discretisation.
struct RemapSpec {
  int every_steps = 0;       ///< 0: not by step count
  double max_stretch = 0.0;  ///< λ_max / λ_min of F since the last discretisation (0: not by distortion)
  double spacing = 0.0;      ///< target nodal spacing of the new node sets
  int max_remaps = 1000;
  [[nodiscard]] bool active() const { return every_steps > 0 || max_stretch > 0.0; }
};

/// The time integration of a forming run: Newton load steps (quasi-static), or explicit
/// dynamics with a lumped mass over the press's physical duration (LS-DYNA's way; mass scaling
/// and damping for quasi-static processes), one force.csv row every steps.max_step of the load.
struct DrivingSpec {
  bool explicit_dynamics = false;
  ExplicitDynamicsOptions options;  ///< options.seconds_per_load_time: the stroke's duration [s]
};

struct FormingSpec {
  ElasticModel model = ElasticModel::Axisymmetric;
  std::shared_ptr<const FiniteStrainMaterial> material;  ///< from the registry ([material] type)
  IsotropicElastic elastic;  ///< E, ν of the material's linearisation (scales of the BC methods)
  VolumetricTreatment volumetric = VolumetricTreatment::CellMean;
  MethodInfo method;
  std::vector<PrescribedMotion<2>> motions;
  std::vector<std::string> motion_names;  ///< one per motion (force.csv columns)
  std::vector<FormingTool> tools;
  /// Motions and tools whose axial forces add up to the press force (column "force").
  std::vector<std::string> press_parts;
  std::function<double(double t)> stroke = [](double t) { return t; };  ///< stroke at load time t
  StepControl steps;
  NewtonOptions newton;
  DrivingSpec driving;
  BcOptions bc;
  SolverOptions solver;
  std::vector<double> report_strokes;                  ///< strokes at which the summary gives the force
  std::vector<std::pair<std::string, Vec<2>>> probes;  ///< reference points: ε_p at the nearest point
  int vtk_every = 5;                                   ///< .vtu every n steps (0: none), and the last
  /// Strokes the stepping lands on exactly; at each the run writes a .vtu (when vtk_every > 0)
  /// and the summary's "snapshots" gives the nodal spacing and the largest ε_p there.
  std::vector<double> snapshot_strokes;
  std::function<double(double stroke)> time_of_stroke;  ///< inverse of stroke (needed with snapshots)
  RemapSpec remap;
  bool show_progress = false;
  int checkpoint_every =
      0;              ///< checkpoint.bin every n converged steps, at a stop and at the end (0: only when a step fails)
  int max_steps = 0;  ///< stop after this many converged steps in all (0: run to the end of the stroke)
  bool restart = false;  ///< continue from out_dir/checkpoint.bin
};

}  // namespace xefg
