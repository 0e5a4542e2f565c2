// SPDX-License-Identifier: GPL-3.0-or-later
#include "MGMMotionMap.h"

#include "MGMFilter.h"

#include <vector>

namespace mgm
{
void MotionFunction::Build(const MotionParameters& parameters,
  const Association& association,
  const double* nodes,
  const double* particles,
  std::size_t numberOfParticles,
  const double* omega)
{
  this->Shape.reset();
  std::vector<std::int64_t> clusters;
  if (parameters.Method == MotionMethod::RBF || parameters.Method == MotionMethod::ShapeMatching)
  {
    clusters.resize(association.NumberOfNodes);
    LabelClusters(association.Ids, association.NumberOfNodes, association.Width, clusters.data());
  }
  switch (parameters.Method)
  {
    case MotionMethod::Translation:
    case MotionMethod::Mean:
      this->Linear = MeanMapping(association, parameters.Method == MotionMethod::Translation);
      break;
    case MotionMethod::WeightedMean:
      this->Linear = WeightedMeanMapping(association, nodes, particles, parameters.Kernel);
      break;
    case MotionMethod::Barycentric:
      this->Linear = BarycentricMapping(association, nodes, particles);
      break;
    case MotionMethod::RBF:
      this->Linear = RBFMapping(
        association, clusters.data(), nodes, particles, parameters.Kernel, parameters.AffineTerm);
      break;
    case MotionMethod::ShapeMatching:
      this->Linear = LinearMapping();
      this->Shape.reset(new ShapeMatching(association,
        clusters.data(),
        nodes,
        particles,
        numberOfParticles,
        omega,
        parameters.Mode,
        parameters.Beta));
      break;
  }
}

void MotionFunction::Apply(const double* nodes,
  std::size_t numberOfNodes,
  const double* particles,
  const double* current,
  double* moved,
  double* displacements) const
{
  if (this->Shape)
  {
    this->Shape->Apply(nodes, current, moved, displacements);
  }
  else
  {
    ApplyLinearMapping(
      this->Linear, nodes, numberOfNodes, particles, current, moved, displacements);
  }
}

std::size_t MotionFunction::Fallbacks() const
{
  return this->Shape ? this->Shape->Fallbacks() : this->Linear.Fallbacks;
}

std::string MotionFunction::FallbackReason() const
{
  return this->Shape ? this->Shape->FallbackReason() : this->Linear.FallbackReason;
}
} // namespace mgm
