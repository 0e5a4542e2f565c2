// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMMotionMap
 * @brief   Motion mapping: moves the mesh vertices by their particles (paper 4.2).
 *
 * Each vertex follows the particles the geometrical mapping gave it (`MGM_ParticleIds`
 * from vtkMGMFilter, else `MGM_FloodIds` from vtkMGMFlood), measured from the initial
 * frame (the rest shape Flood recorded):
 *  - TRANSLATION: the displacement of the first (best) particle: a translating block.
 *  - MEAN: the mean displacement of the vertex's particles (eq. 3); with one particle per
 *    vertex this is the "direct mapping" of Table 1.
 *  - WEIGHTED_MEAN: eq. 4 normalised by eq. 5, with the decreasing Kernel phi.
 *  - BARYCENTRIC: eq. 6, the barycentric coordinates of the vertex in the tetrahedron of
 *    its first 4 non-coplanar particles at rest (extrapolating outside it).
 *  - RBF: eq. 7 per cluster (`MGM_Cluster`): a displacement field interpolating the
 *    particles' displacements with the Kernel, plus an affine term (PolynomialTerm).
 *  - SHAPE_MATCHING: eq. 1 per cluster: the best rigid transformation of the cluster's
 *    particles, or Müller et al. 2005's linear and quadratic fits blended with it (Beta).
 * What depends on the rest shape (weights, coordinates, factorised RBF systems, shape
 * matching's rest matrices) is computed once and kept while only time changes; every
 * frame is then one pass over the vertices. Particle sets that cannot carry a method
 * (coplanar or coincident particles: singular systems) are detected at rest, reported in
 * one warning, and use the documented fallback: barycentric and RBF take the mean (RBF
 * first reduces its affine term to a constant), shape matching takes the highest fit the particles
 * carry (quadratic, linear, rigid, translation).
 *
 * Port 0: the output of vtkMGMFilter (or vtkMGMFlood). Port 1: the particles, a temporal
 * source. The output reports the particles' TIME_STEPS and shows the frame of the
 * requested time (the last time step at or before it). Particles are matched to the rest
 * shape by their `ParticleId` point array, else by index.
 *
 * Output: the moved mesh with every input array, plus `MGM_Displacement` (point data).
 *
 * @sa vtkMGMFlood vtkMGMFilter
 */
#ifndef vtkMGMMotionMap_h
#define vtkMGMMotionMap_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkMGMStage.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkInformationObjectBaseKey;
class vtkPointSet;
class vtkUnstructuredGrid;
namespace mgm
{
struct MotionParameters;
}
class vtkMGMKernel;

class MGMFILTERS_EXPORT vtkMGMMotionMap : public vtkMGMStage
{
public:
  static vtkMGMMotionMap* New();
  vtkTypeMacro(vtkMGMMotionMap, vtkMGMStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    TRANSLATION = 0,
    MEAN = 1,
    WEIGHTED_MEAN = 2,
    BARYCENTRIC = 3,
    RBF = 4,
    SHAPE_MATCHING = 5,
  };
  enum ShapeMatchingModeType
  {
    RIGID = 0,
    LINEAR = 1,
    QUADRATIC = 2,
  };
  enum ReferenceType
  {
    INITIAL = 0,  ///< displacements from the rest shape (first time step)
    PREVIOUS = 1, ///< eq. 2: from the previous time step, the mapping rebuilt on it
  };

  ///@{
  /// How the particles' displacements move a vertex. Default MEAN.
  vtkSetClampMacro(Method, int, TRANSLATION, SHAPE_MATCHING);
  vtkGetMacro(Method, int);
  void SetMethodToTranslation() { this->SetMethod(TRANSLATION); }
  void SetMethodToMean() { this->SetMethod(MEAN); }
  void SetMethodToWeightedMean() { this->SetMethod(WEIGHTED_MEAN); }
  void SetMethodToBarycentric() { this->SetMethod(BARYCENTRIC); }
  void SetMethodToRBF() { this->SetMethod(RBF); }
  void SetMethodToShapeMatching() { this->SetMethod(SHAPE_MATCHING); }
  ///@}

  ///@{
  /// The radial function of WEIGHTED_MEAN and RBF. Default a vtkMGMGaussianKernel
  /// (shape parameter 1).
  void SetKernel(vtkMGMKernel* kernel);
  vtkGetObjectMacro(Kernel, vtkMGMKernel);
  ///@}

  ///@{
  /// The vertices (or clusters) of the mapping last built whose particles cannot carry the
  /// method, and use its fallback (barycentric and RBF: the mean; shape matching: the
  /// highest mode the particles carry), and the first one's reason. They follow from the
  /// setting and the rest shape and are said once, as information (vtkLogger INFO), when
  /// the mapping is built.
  vtkGetMacro(NumberOfFallbacks, vtkIdType);
  const char* GetFallbackReason() const { return this->FallbackReason.c_str(); }
  ///@}

  /// The kernel a custom-kernel mapping used, on the output data object's information,
  /// for vtkMGMTear (the motion record in the field data names built-in kernels only).
  static vtkInformationObjectBaseKey* KERNEL();

  ///@{
  /// RBF: add the affine term a_0 + a . x of eq. 7 (then affine motions are reproduced
  /// exactly). Default on.
  vtkSetMacro(PolynomialTerm, bool);
  vtkGetMacro(PolynomialTerm, bool);
  vtkBooleanMacro(PolynomialTerm, bool);
  ///@}

  ///@{
  /// SHAPE_MATCHING: the fit. Default RIGID.
  vtkSetClampMacro(ShapeMatchingMode, int, RIGID, QUADRATIC);
  vtkGetMacro(ShapeMatchingMode, int);
  void SetShapeMatchingModeToRigid() { this->SetShapeMatchingMode(RIGID); }
  void SetShapeMatchingModeToLinear() { this->SetShapeMatchingMode(LINEAR); }
  void SetShapeMatchingModeToQuadratic() { this->SetShapeMatchingMode(QUADRATIC); }
  ///@}

  ///@{
  /// SHAPE_MATCHING linear and quadratic: beta in T = beta A + (1 - beta) R, in [0, 1].
  /// 0 is rigid, 1 the unconstrained fit. Default 0.5.
  vtkSetClampMacro(Beta, double, 0.0, 1.0);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /// SHAPE_MATCHING: the particles' point array of eq. 1's weights omega (> 0), read with
  /// the frame that builds the mapping. Default none: 1 for every particle.
  void SetShapeMatchingWeightArrayName(const char* name); ///< "(none)", ParaView's empty choice, is empty
  vtkGetStringMacro(ShapeMatchingWeightArrayName);
  ///@}

  /// The MTime also follows the kernel's.
  vtkMTimeType GetMTime() override;

  ///@{
  /// The frame displacements are measured from. INITIAL (default): the rest shape,
  /// x^t = x^0 + D. PREVIOUS: the frame before (eq. 2), x^t = x^{t-1} + D(x^{t-1}), the
  /// mapping's weights rebuilt on every frame: stepping forward continues from the last
  /// frame computed, stepping back recomputes from the first, any change starts again.
  vtkSetClampMacro(Reference, int, INITIAL, PREVIOUS);
  vtkGetMacro(Reference, int);
  void SetReferenceToInitial() { this->SetReference(INITIAL); }
  void SetReferenceToPrevious() { this->SetReference(PREVIOUS); }
  ///@}

protected:
  vtkMGMMotionMap();
  ~vtkMGMMotionMap() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ForgetPartialWork() override;

  int Method = MEAN;
  int Reference = INITIAL;
  vtkMGMKernel* Kernel = nullptr;
  bool PolynomialTerm = true;
  int ShapeMatchingMode = RIGID;
  double Beta = 0.5;
  char* ShapeMatchingWeightArrayName = nullptr;

private:
  struct Cache;
  struct Inputs;
  /// Read and check the rest shape's arrays, unless kept from an unchanged input, and the
  /// particles of a frame (both throw mgm::Error with the message).
  void ReadRest(vtkUnstructuredGrid* input, Inputs& in) const;
  void ReadFrame(vtkPointSet* particles, double step, Inputs& in) const;
  /// The moved nodes; false when another pass is needed (previous-frame reference).
  /// Moves the nodes; `displaced` says whether `displacements` (moved - rest) were
  /// written in the same pass (the rest reference) or are left to the caller.
  bool MoveNodes(vtkInformation* request,
    vtkUnstructuredGrid* input,
    const Inputs& in,
    const mgm::MotionParameters& parameters,
    double* movedNodes,
    double* displacements,
    bool& displaced);
  std::unique_ptr<Cache> Mapping;
  std::unique_ptr<Inputs> Known;
  double RequestedStep = 0.0;
  vtkIdType NumberOfFallbacks = 0;
  std::string FallbackReason;
  vtkMGMMotionMap(const vtkMGMMotionMap&) = delete;
  void operator=(const vtkMGMMotionMap&) = delete;
};

#endif
