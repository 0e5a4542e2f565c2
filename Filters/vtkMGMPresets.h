// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMGMPresets
 * @brief   Table 1 of the paper (and the settings of Figures 7 and 8) as named presets.
 *
 * The paper (section 5, Table 1) shows that published mappings are particular settings of
 * the MGM: a flood, a filtering, a motion function and whether events tear. Each preset
 * here is one such row; Apply sets every parameter of the four stages that the row
 * defines (the others keep their values). Distances (the "distance based" filtering, the
 * kernels' widths) are written in units of the particles' spacing at rest (the median
 * distance from a particle to its nearest neighbour, ParticleSpacing), so a preset works
 * on any scale.
 *
 * Presets whose name starts with a citation tag (MKN04, PKA05, MHTG05, MHHR07, RJ07,
 * ACF07, SOG08, AOW08) are the rows of Table 1; Fig7-* are Figure 7's six settings
 * (topological flood, at least 10 or 24 particles; Gaussian RBF, spline RBF, mean) and
 * Fig8-* Figure 8's three (Gaussian RBF wrinkles, localised shape matching clusters,
 * smooth spline).
 *
 * @sa vtkMGMFlood vtkMGMFilter vtkMGMMotionMap vtkMGMTear
 */
#ifndef vtkMGMPresets_h
#define vtkMGMPresets_h

#include "MGMFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class vtkMGMFilter;
class vtkMGMFlood;
class vtkMGMMotionMap;
class vtkMGMTear;
class vtkPointSet;

class MGMFILTERS_EXPORT vtkMGMPresets : public vtkObject
{
public:
  static vtkMGMPresets* New();
  vtkTypeMacro(vtkMGMPresets, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The presets, numbered from 0, in the order of Table 1 then Figures 7 and 8.
  static int GetNumberOfPresets();
  static const char* GetName(int i);
  /// The published method (authors, title, venue, year) or the figure.
  static const char* GetCitation(int i);
  /// Table 1's classification: flood / filtering / motion / events.
  static const char* GetClassification(int i);
  /// What it sets, in one line.
  static const char* GetDescription(int i);
  /// Whether the preset tears (events on).
  static bool GetTears(int i);
  /// The index of a preset by name (exact, case-sensitive), -1 when there is none.
  static int FindPreset(const char* name);
  /// Every name, separated by ", " (for messages).
  static std::string GetNames();
  ///@}

  /// The median distance from a rest particle to its nearest neighbour; 0 for fewer than
  /// two particles or coincident ones.
  static double ParticleSpacing(vtkPointSet* particles);

  /**
   * Set the parameters the preset defines on the stages (any may be null: it is left
   * out). `spacing` is the particles' spacing at rest (ParticleSpacing); counts of
   * particles are kept to `numberOfParticles` when it is positive (a row's "16 best" on 10
   * particles keeps the 10). Returns an empty string, or what is wrong (an unknown name,
   * with the list of names; a spacing that is not positive for a preset that measures
   * distances); nothing is changed then.
   */
  static std::string Apply(const char* name,
    double spacing,
    int numberOfParticles,
    vtkMGMFlood* flood,
    vtkMGMFilter* filter,
    vtkMGMMotionMap* motion,
    vtkMGMTear* tear);

protected:
  vtkMGMPresets() = default;
  ~vtkMGMPresets() override = default;

private:
  vtkMGMPresets(const vtkMGMPresets&) = delete;
  void operator=(const vtkMGMPresets&) = delete;
};

#endif
