// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMMassInteractionSource
 * @brief   A temporal particle motion from a small mass-interaction network (paper 3.1).
 *
 * In the spirit of CORDIS-ANIMA: point masses, links (a damped spring with a rest length,
 * which breaks past BreakingElongation and yields plastically past PlasticYield),
 * gravity, a viscous Drag against the still air, a floor, fixed and driven points; integrated with
 * velocity Verlet at TimeStep, one output frame every StepsPerOutput steps (NumberOfOutputs frames
 * from t = 0). A time step beyond the integrator's stability bound is refused with the bound in the
 * message.
 *
 * The network is
 *  - a LATTICE of spacing LatticeSpacing filling Bounds, or the inside of the mesh on
 *    the optional input port 0 (every point linked to its 26 lattice neighbours, and to the
 *    points up to 2 spacings away when that makes fewer than 6 links), or
 *  - SAMPLED: NumberOfSamples points drawn (Seed) inside the mesh or Bounds, each linked
 *    to its NumberOfNeighbors nearest, or
 *  - read from NetworkFileName (the text format of MGMMassInteraction.h:
 *    `mass X Y Z M [fixed]`, `link A B K C [REST [BREAK [YIELD]]]`, `gravity GX GY GZ`,
 *    `floor HEIGHT [K [C]]`, `contact DISTANCE K [C]`), which then gives the whole model.
 *
 * Scenarios, each one parameter set on the network's bounding box (long axis = its
 * largest extent), over the whole run:
 *  - PULL_APART: the two end layers are pulled apart to 1.3 times the length; the links
 *    across the middle break past 5 % elongation (so it tears there), the others hold;
 *  - DROP: gravity pulls the network onto a floor a quarter of its height below it;
 *  - TWIST: one end layer is fixed, the other turns a quarter turn about the long axis;
 *  - SHATTER: DROP, the network cut into NumberOfFragments pieces (the masses nearest to
 *    each of NumberOfFragments masses drawn with Seed): the links between two pieces
 *    break past 1 % elongation, the others never, and the masses are in contact (at 0.9
 *    times the shortest link unless ContactDistance is set), so the pieces that break
 *    off on the floor do not pass through each other;
 *  - PLASTIC_BEND: one end layer is fixed, the other turns 45 degrees about it over the
 *    first half of the run and is then let go; links yield at 2 % and a drag of 5 N s/m
 *    per kg settles it, so it stays bent.
 * CUSTOM uses the properties as they are (no driven points); the default is PULL_APART.
 * A network file gives the whole model: no scenario applies to it.
 *
 * Output (vtkPolyData, temporal): the masses at the requested time with vertex cells,
 * line cells for the intact links, point arrays `ParticleId` and `Velocity`, field array
 * `BrokenLinks` (3 components: the two ParticleIds and the time each link broke, for the
 * links broken so far). Masses are ParticleIds 0, 1, ...
 */
#ifndef vtkMGMMassInteractionSource_h
#define vtkMGMMassInteractionSource_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkDataSet;
class vtkMultiProcessController;

class MGMFILTERS_EXPORT vtkMGMMassInteractionSource : public vtkPolyDataAlgorithm
{
public:
  static vtkMGMMassInteractionSource* New();
  vtkTypeMacro(vtkMGMMassInteractionSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ScenarioType
  {
    CUSTOM = 0,
    PULL_APART = 1,
    DROP = 2,
    TWIST = 3,
    PLASTIC_BEND = 4,
    SHATTER = 5,
  };
  enum NetworkType
  {
    LATTICE = 0,
    SAMPLED = 1,
  };

  ///@{
  /// A ready-made motion. Default PULL_APART (as in ParaView: the default source moves,
  /// and tears its default box, Data/beam.vtu's, in two); CUSTOM uses the properties alone.
  vtkSetClampMacro(Scenario, int, CUSTOM, SHATTER);
  vtkGetMacro(Scenario, int);
  void SetScenarioToCustom() { this->SetScenario(CUSTOM); }
  void SetScenarioToPullApart() { this->SetScenario(PULL_APART); }
  void SetScenarioToDrop() { this->SetScenario(DROP); }
  void SetScenarioToTwist() { this->SetScenario(TWIST); }
  void SetScenarioToPlasticBend() { this->SetScenario(PLASTIC_BEND); }
  void SetScenarioToShatter() { this->SetScenario(SHATTER); }
  ///@}

  ///@{
  /// How the masses are placed. Default LATTICE.
  vtkSetClampMacro(Network, int, LATTICE, SAMPLED);
  vtkGetMacro(Network, int);
  void SetNetworkToLattice() { this->SetNetwork(LATTICE); }
  void SetNetworkToSampled() { this->SetNetwork(SAMPLED); }
  ///@}

  ///@{
  /// A network file (see the class description); empty (default): build the network.
  vtkSetStringMacro(NetworkFileName);
  vtkGetStringMacro(NetworkFileName);
  ///@}

  ///@{
  /// The box the network fills without an input mesh. Default that of Data/beam.vtu:
  /// 0 10 -1 1 -1 1.
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /// Distance between lattice points. Default 1.
  vtkSetClampMacro(LatticeSpacing, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(LatticeSpacing, double);
  ///@}

  ///@{
  /// SAMPLED: the number of masses (default 50) and the neighbours each links to (default 6).
  /// Seed (default 2012): of the samples, and of SHATTER's fragments.
  vtkSetClampMacro(NumberOfSamples, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfSamples, int);
  vtkSetClampMacro(NumberOfNeighbors, int, 1, 64);
  vtkGetMacro(NumberOfNeighbors, int);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Physics of the built network (kg, N/m, N s/m, ratios). Negative masses or
  /// stiffnesses are refused at execution with a message.
  vtkSetMacro(Mass, double);
  vtkGetMacro(Mass, double);
  vtkSetMacro(Stiffness, double);
  vtkGetMacro(Stiffness, double);
  vtkSetMacro(Damping, double);
  vtkGetMacro(Damping, double);
  vtkSetMacro(BreakingElongation, double);
  vtkGetMacro(BreakingElongation, double);
  vtkSetMacro(PlasticYield, double);
  vtkGetMacro(PlasticYield, double);
  vtkSetVector3Macro(Gravity, double);
  vtkGetVector3Macro(Gravity, double);
  vtkSetMacro(Drag, double);
  vtkGetMacro(Drag, double);
  vtkSetMacro(Floor, bool);
  vtkGetMacro(Floor, bool);
  vtkBooleanMacro(Floor, bool);
  vtkSetMacro(FloorHeight, double);
  vtkGetMacro(FloorHeight, double);
  ///@}

  ///@{
  /// Contact (CORDIS-ANIMA's buffer interaction): two masses closer than ContactDistance
  /// push apart with the links' Stiffness and Damping. Default 0: none (SHATTER: 0.9 times
  /// the shortest link).
  vtkSetClampMacro(ContactDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ContactDistance, double);
  ///@}

  ///@{
  /// SHATTER: the pieces the network breaks into. Default 5.
  vtkSetClampMacro(NumberOfFragments, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfFragments, int);
  ///@}

  ///@{
  /// Integration: the step (s, default 0.002), steps per output frame (default 10) and
  /// number of output frames (default 60).
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  vtkSetClampMacro(StepsPerOutput, int, 1, VTK_INT_MAX);
  vtkGetMacro(StepsPerOutput, int);
  vtkSetClampMacro(NumberOfOutputs, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfOutputs, int);
  ///@}

  ///@{
  /// The threads of the simulation's parallel loops (OpenMP): 0 (default) as many as the
  /// process allows, else at most n. The motion does not depend on it.
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// The largest stable time step of the network the last execution built (s).
  vtkGetMacro(StableTimeStep, double);

protected:
  /// vtkMGMExecutive: an aborted run is computed again on the next update.
  vtkExecutive* CreateDefaultExecutive() override;
  vtkMGMMassInteractionSource();
  ~vtkMGMMassInteractionSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// Under MPI: a collective step that another process failed ends here, with its message.
  vtkTypeBool ProcessRequest(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scenario = PULL_APART;
  int Network = LATTICE;
  char* NetworkFileName = nullptr;
  double Bounds[6] = { 0, 10, -1, 1, -1, 1 };
  double LatticeSpacing = 1.0;
  int NumberOfSamples = 50;
  int NumberOfNeighbors = 6;
  int Seed = 2012;
  double Mass = 1.0;
  double Stiffness = 100.0;
  double Damping = 0.5;
  double BreakingElongation = 0.0;
  double PlasticYield = 0.0;
  double Gravity[3] = { 0, 0, 0 };
  double Drag = 0.0;
  bool Floor = false;
  double FloorHeight = -2.0;
  double ContactDistance = 0.0;
  int NumberOfFragments = 5;
  double TimeStep = 0.002;
  int NumberOfThreads = 0;
  int StepsPerOutput = 10;
  int NumberOfOutputs = 60;
  double StableTimeStep = 0.0;

private:
  /// Build the network of the properties and integrate the whole run (throws mgm::Error).
  void Simulate(vtkDataSet* mesh);
  /// The output at the requested time: the frame at or before it.
  void WriteFrame(vtkInformationVector* outputVector) const;
  /// Collective: the first process's network and motion, on every process.
  void ShareSimulation(vtkMultiProcessController* controller);
  struct Cache;
  std::unique_ptr<Cache> Simulation;
  vtkMGMMassInteractionSource(const vtkMGMMassInteractionSource&) = delete;
  void operator=(const vtkMGMMassInteractionSource&) = delete;
};

#endif
