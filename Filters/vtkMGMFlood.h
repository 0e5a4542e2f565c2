// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMFlood
 * @brief   Weighting step of the geometrical mapping (paper 4.1.1).
 *
 * Gives every (node, particle) pair a weight and keeps the K best particles of each node
 * (early termination, 4.1.2). Nodes are the mesh vertices (NodeDimension 0, output on
 * point data) or its volumes (NodeDimension 3, output on cell data).
 *
 * Metrics:
 *  - GEOMETRIC: the Euclidean distance between the node (vertex, or volume centroid) and
 *    the particle at rest (the particles' first time step).
 *  - TOPOLOGICAL: a Dijkstra flood over the cell graph (nodes of dimension i, arcs the
 *    adjacencies through cells of dimension j, ArcDimension) from each particle's roots;
 *    every arc weighs 1, roots 0 (Figure 2).
 *  - HYBRID: the same flood with geometric arc weights: the arc's length (distance
 *    between its two nodes) by default, or the mean of a named node array
 *    (ArcWeightArrayName, e.g. cell volumes); NodeWeightArrayName adds a node's value to
 *    every path entering it; roots weigh their distance to the particle.
 * Roots (topological and hybrid): the nearest node (NEAREST_VERTEX), the NumberOfRoots
 * nearest nodes (NEAREST_VERTICES), or the nodes of the volume containing the particle
 * (ENCLOSING_CELL; a particle outside the mesh falls back to its nearest node, with a
 * warning that names it). Minimal weights win when several paths reach a node.
 *
 * Port 0: the volumetric mesh (vtkUnstructuredGrid: tetrahedra, hexahedra, wedges,
 * pyramids, voxels, polyhedra; other cells are left out of the graph). Port 1: the
 * particles (any vtkPointSet, temporal or not; optional point array `ParticleId`).
 *
 * Output: the mesh with `MGM_FloodIds` (K components: ParticleId values, ascending by
 * weight, -1 padded) and `MGM_FloodWeights` (-1 padded); with WeightParticleId >= 0,
 * `MGM_ParticleWeight`: that particle's whole weight field, -1 where it does not reach
 * (Figure 3's view). Field data `MGM_RestParticles` / `MGM_RestParticleIds` carry the rest
 * shape downstream. The output carries no TIME_STEPS: moving in time never re-executes
 * the flood. Nodes that no particle reaches (a component without particles, a cut-off)
 * are reported with a warning; vtkMGMFilter decides how they move.
 *
 * A mesh split over processes: the geometric flood is local, the topological and hybrid
 * ones join the pieces over their borders; a split mesh without global point ids is
 * numbered here (vtkGenerateGlobalIds) for any metric, and the output carries the ids.
 *
 * @sa vtkMGMFilter vtkMGMMotionMap
 */
#ifndef vtkMGMFlood_h
#define vtkMGMFlood_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMStage.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkPointSet;
class vtkMultiProcessController;
class vtkUnstructuredGrid;

class MGMFILTERS_EXPORT vtkMGMFlood : public vtkMGMStage
{
public:
  static vtkMGMFlood* New();
  vtkTypeMacro(vtkMGMFlood, vtkMGMStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MetricType
  {
    GEOMETRIC = 0,
    TOPOLOGICAL = 1,
    HYBRID = 2,
  };
  enum RootModeType
  {
    NEAREST_VERTEX = 0,
    NEAREST_VERTICES = 1,
    ENCLOSING_CELL = 2,
  };

  ///@{
  /// The weight of a (node, particle) pair. Default GEOMETRIC.
  vtkSetClampMacro(Metric, int, GEOMETRIC, HYBRID);
  vtkGetMacro(Metric, int);
  void SetMetricToGeometric() { this->SetMetric(GEOMETRIC); }
  void SetMetricToTopological() { this->SetMetric(TOPOLOGICAL); }
  void SetMetricToHybrid() { this->SetMetric(HYBRID); }
  ///@}

  ///@{
  /// Dimension of the graph's nodes: 0 (vertices, default) or 3 (volumes).
  vtkSetMacro(NodeDimension, int);
  vtkGetMacro(NodeDimension, int);
  ///@}

  ///@{
  /// Dimension of the cells that make two nodes adjacent: for vertex nodes 1 (edges,
  /// default), 2 (faces) or 3 (volumes); for volume nodes 0 (vertices), 1 (edges) or
  /// 2 (faces). Another pair is refused with a message.
  vtkSetMacro(ArcDimension, int);
  vtkGetMacro(ArcDimension, int);
  ///@}

  ///@{
  /// HYBRID: name of a node array (point data for vertex nodes, cell data for volume
  /// nodes) whose mean over an arc's two nodes is the arc's weight. Default none: the
  /// arc's length.
  void SetArcWeightArrayName(const char* name); ///< "(none)", ParaView's empty choice, is empty
  vtkGetStringMacro(ArcWeightArrayName);
  ///@}

  ///@{
  /// HYBRID: name of a node array added to every path that enters the node. Default none.
  void SetNodeWeightArrayName(const char* name); ///< "(none)", ParaView's empty choice, is empty
  vtkGetStringMacro(NodeWeightArrayName);
  ///@}

  ///@{
  /// Roots of each particle's flood (topological and hybrid). Default NEAREST_VERTEX.
  vtkSetClampMacro(RootMode, int, NEAREST_VERTEX, ENCLOSING_CELL);
  vtkGetMacro(RootMode, int);
  void SetRootModeToNearestVertex() { this->SetRootMode(NEAREST_VERTEX); }
  void SetRootModeToNearestVertices() { this->SetRootMode(NEAREST_VERTICES); }
  void SetRootModeToEnclosingCell() { this->SetRootMode(ENCLOSING_CELL); }
  ///@}

  ///@{
  /// k, the number of roots in NEAREST_VERTICES mode. Default 4; values below 1 are
  /// raised to 1 with a warning.
  void SetNumberOfRoots(int k);
  vtkGetMacro(NumberOfRoots, int);
  ///@}

  ///@{
  /// K, the number of best particles kept for each node. Default 8; values below 1 are
  /// raised to 1 with a warning. The output arrays have min(K, number of particles)
  /// components: a node cannot keep more particles than there are.
  void SetMaximumNumberOfParticles(int k);
  vtkGetMacro(MaximumNumberOfParticles, int);
  ///@}

  ///@{
  /// Pairs whose weight exceeds the cut-off are not kept, and the flood stops there.
  /// Default -1: no cut-off. Units: those of the weight.
  vtkSetMacro(Cutoff, double);
  vtkGetMacro(Cutoff, double);
  ///@}

  ///@{
  /// ParticleId whose whole weight field is written as `MGM_ParticleWeight` (Figure 3).
  /// Default -1: none.
  vtkSetMacro(WeightParticleId, vtkIdType);
  vtkGetMacro(WeightParticleId, vtkIdType);
  ///@}

  /// Seconds the last execution spent building the graph (adjacencies; 0 when the graph of
  /// the unchanged mesh was kept: it is rebuilt only when the mesh or the graph's
  /// dimensions change), and flooding.
  vtkGetMacro(GraphTime, double);
  vtkGetMacro(FloodTime, double);

  /// Of the last execution on a piece of a mesh split over processes: the bytes this
  /// process received from the others, and the floods it ran (1 + the rounds of the
  /// pieces' trade). 0 and 1 on one process.
  vtkGetMacro(BytesExchanged, double);
  vtkGetMacro(NumberOfFloods, int);

protected:
  vtkMGMFlood();
  ~vtkMGMFlood() override;

  int Execute(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// A mesh split into pieces: every process runs, the empty pieces too, whatever the
  /// metric (a mesh without global ids is numbered by all together; the topological and
  /// hybrid floods join the pieces, vtkMGMPieces.h).
  bool ExecutesOnEmptyPieces() const override { return true; }

  int Metric = GEOMETRIC;
  int NodeDimension = 0;
  int ArcDimension = 1;
  char* ArcWeightArrayName = nullptr;
  char* NodeWeightArrayName = nullptr;
  int RootMode = NEAREST_VERTEX;
  int NumberOfRoots = 4;
  int MaximumNumberOfParticles = 8;
  double Cutoff = -1.0;
  vtkIdType WeightParticleId = -1;
  double GraphTime = 0.0;
  double FloodTime = 0.0;
  double BytesExchanged = 0.0;
  int NumberOfFloods = 1;

private:
  struct MeshCache;
  struct Run;
  std::unique_ptr<MeshCache> Meshes;
  /// Check the mesh and extract its points and cells, unless the cache holds them; a piece
  /// of a split mesh may be empty.
  void PrepareMesh(vtkUnstructuredGrid* mesh, bool piece);
  /// Read and check the particles and settings of one execution (throws mgm::Error).
  void ReadInputs(vtkPointSet* particles, Run& run) const;
  /// The K best particles of every node (paper 4.1.1); of the whole mesh when `pieces`
  /// (the processes of a split mesh; collective then) is not null.
  void FloodNodes(vtkUnstructuredGrid* mesh, Run& run, vtkMultiProcessController* pieces);
  /// The hybrid metric's arc and node weights into `run.Costs`; a problem, or empty.
  std::string ReadCosts(vtkUnstructuredGrid* mesh, Run& run) const;
  /// Each particle's roots (of all pieces when `pieces`), said when some lie outside.
  void FindRoots(vtkUnstructuredGrid* mesh, Run& run, vtkMultiProcessController* pieces);
  /// Warn about the particles far outside the mesh.
  void ReportOutside(vtkUnstructuredGrid* mesh, const Run& run);
  /// Warn about the nodes no particle reaches (of all pieces when `pieces`; a `piece` of a
  /// split mesh flooded alone says nothing, its neighbours' particles are not its own).
  void ReportUnreached(const Run& run, vtkMultiProcessController* pieces, bool piece);
  /// Figure 3's view: the weight field of WeightParticleId (empty when none).
  std::vector<double> WeightField(const Run& run, vtkMultiProcessController* pieces);
  /// The output: the mesh with the run's arrays (their particle indices become particle ids).
  void Package(vtkUnstructuredGrid* mesh,
    Run& run,
    const std::vector<double>& field,
    vtkUnstructuredGrid* output) const;
  vtkMGMFlood(const vtkMGMFlood&) = delete;
  void operator=(const vtkMGMFlood&) = delete;
};

#endif
