// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMFilter
 * @brief   Filtering step of the geometrical mapping (paper 4.1.2).
 *
 * Multiplies the flood's weights by each particle's coefficient (point array `Influence`
 * on the particles, default 1; Figure 3), then keeps for every node a subset of its
 * candidates, by one of the rules of Table 1:
 *  - NEAREST: the particle of least weight ("one particle per vertex");
 *  - COUNT: the Count best ("distance based");
 *  - INTERVAL: the weights within [Low, High] — relative to the node's best weight
 *    (weight - best, RelativeInterval on, default) or absolute;
 *  - AT_LEAST: the interval's particles, completed with the next best up to Count
 *    (Figure 7 keeps at least 10 and at least 24);
 *  - NON_PLANAR: the 4 best that are not coplanar at rest, coplanar candidates skipped
 *    (CGAL's exact orientation predicate; SOFA's barycentric mapping);
 *  - INSIDE_VOLUME: the candidates lying inside the volumes around the node (the
 *    volumes sharing the vertex, or the volume itself; Müller et al. 2005).
 * A node left with no particle (unreached by the flood, or emptied by the rule) is
 * handled as Unreached says: STATIC (it keeps no particle and does not move, default),
 * NEAREST_PARTICLE (it takes the geometrically nearest particle at rest) or UNREACHED_ERROR.
 *
 * Port 0: the output of vtkMGMFlood. Port 1 (optional): the particles, read at their
 * first time step for the coefficients.
 *
 * Output: the input plus `MGM_ParticleIds` (ParticleId values ascending by scaled
 * weight, -1 padded), `MGM_Weights` (scaled weights, -1 padded) and `MGM_Cluster` (nodes
 * with the same particle set share an id; the sets numbered in ascending order of their
 * particle indices, the same on every piece of a split mesh), on the flood's attributes
 * (point data for vertex nodes, cell data for volume nodes).
 *
 * @sa vtkMGMFlood vtkMGMMotionMap
 */
#ifndef vtkMGMFilter_h
#define vtkMGMFilter_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMStage.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <cstddef> // for std::size_t
#include <cstdint> // for std::int64_t
#include <string>  // for std::string
#include <vector>  // for std::vector

class vtkIdTypeArray;
class vtkMultiProcessController;
class vtkPointSet;
class vtkUnstructuredGrid;
namespace mgm
{
struct FilterParameters;
namespace vtk
{
struct Particles;
}
}

class MGMFILTERS_EXPORT vtkMGMFilter : public vtkMGMStage
{
public:
  static vtkMGMFilter* New();
  vtkTypeMacro(vtkMGMFilter, vtkMGMStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    NEAREST = 0,
    COUNT = 1,
    INTERVAL = 2,
    AT_LEAST = 3,
    NON_PLANAR = 4,
    INSIDE_VOLUME = 5,
  };
  enum UnreachedType
  {
    STATIC = 0,
    NEAREST_PARTICLE = 1,
    UNREACHED_ERROR = 2, ///< (not ERROR: a macro on some platforms)
  };

  ///@{
  /// Which particles each node keeps. Default NEAREST.
  vtkSetClampMacro(Mode, int, NEAREST, INSIDE_VOLUME);
  vtkGetMacro(Mode, int);
  void SetModeToNearest() { this->SetMode(NEAREST); }
  void SetModeToCount() { this->SetMode(COUNT); }
  void SetModeToInterval() { this->SetMode(INTERVAL); }
  void SetModeToAtLeast() { this->SetMode(AT_LEAST); }
  void SetModeToNonPlanar() { this->SetMode(NON_PLANAR); }
  void SetModeToInsideVolume() { this->SetMode(INSIDE_VOLUME); }
  ///@}

  ///@{
  /// K for COUNT and AT_LEAST; at most the flood's MaximumNumberOfParticles. Default 4;
  /// values below 1 are raised to 1 with a warning.
  void SetCount(int count);
  vtkGetMacro(Count, int);
  ///@}

  ///@{
  /// The weight interval of INTERVAL and AT_LEAST. Default [0, 0]: with RelativeInterval
  /// on, the particles tied with the best.
  vtkSetVector2Macro(Interval, double);
  vtkGetVector2Macro(Interval, double);
  ///@}

  ///@{
  /// On (default): the interval bounds weight - best weight of the node. Off: the weight.
  vtkSetMacro(RelativeInterval, bool);
  vtkGetMacro(RelativeInterval, bool);
  vtkBooleanMacro(RelativeInterval, bool);
  ///@}

  ///@{
  /// What a node with no particle left does. Default STATIC.
  vtkSetClampMacro(Unreached, int, STATIC, UNREACHED_ERROR);
  vtkGetMacro(Unreached, int);
  void SetUnreachedToStatic() { this->SetUnreached(STATIC); }
  void SetUnreachedToNearestParticle() { this->SetUnreached(NEAREST_PARTICLE); }
  void SetUnreachedToError() { this->SetUnreached(UNREACHED_ERROR); }
  ///@}

  ///@{
  /// Name of the particles' point array of coefficients (finite, > 0). Default
  /// "Influence"; when the particles have no array of the default name (or the name is
  /// empty) every coefficient is 1. Any other name must exist: a typo is an error.
  void SetInfluenceArrayName(const char* name); ///< "(none)", ParaView's empty choice, is empty
  vtkGetStringMacro(InfluenceArrayName);
  ///@}

protected:
  vtkMGMFilter();
  ~vtkMGMFilter() override;

  int Execute(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = NEAREST;
  int Count = 4;
  double Interval[2] = { 0.0, 0.0 };
  bool RelativeInterval = true;
  int Unreached = STATIC;
  char* InfluenceArrayName = nullptr;

  /// Over pieces the filter's steps are collective: an empty piece joins them too.
  bool ExecutesOnEmptyPieces() const override { return true; }

private:
  /// Report `problem` (over pieces, vtkMGMStage makes every process learn it); 0.
  int Fail(const std::string& problem);
  /// An empty piece of a split mesh: Execute's collective steps, with nothing of its own.
  int JoinPieces(vtkMultiProcessController* pieces,
    vtkUnstructuredGrid* input,
    vtkPointSet* particles);
  /// INSIDE_VOLUME: for every node, the rest particles inside a volume around it
  /// (compressed rows), of the whole mesh when `pieces`; false (reported) when none is.
  bool ParticlesInsideVolumes(vtkMultiProcessController* pieces,
    vtkUnstructuredGrid* input,
    bool vertexNodes,
    const mgm::vtk::Particles& rest,
    std::vector<std::int64_t>& offsets,
    std::vector<std::int64_t>& allowed);
  /// MGM_Cluster of the selection `ids` (rest indices per node; of all pieces when
  /// `pieces`), then `ids` turned into the particles' ids.
  vtkSmartPointer<vtkIdTypeArray> LabelClusters(vtkMultiProcessController* pieces,
    const mgm::vtk::Particles& rest,
    vtkIdTypeArray* ids) const;
  /// A Count the rule cannot give (more than the particles, or the flood's K): why, or empty.
  std::string CheckCount(int width, std::size_t particles) const;
  /// The rule's settings for the core (the rest particles and the allowed sets apart).
  mgm::FilterParameters CoreParameters() const;
  /// Nodes left without a particle: an error, static, or their nearest particle (Unreached).
  void FillUnreached(vtkUnstructuredGrid* input,
    bool vertexNodes,
    const mgm::vtk::Particles& rest,
    const std::vector<double>& coefficients,
    int count,
    std::int64_t* ids,
    double* weights) const;
  vtkMGMFilter(const vtkMGMFilter&) = delete;
  void operator=(const vtkMGMFilter&) = delete;
};

#endif
