// A tip sweep (analysis.tips): every relaxed surface of a run analysed once
// per tip, so that the statistics can be compared against tip size on the
// same networks. Per task, TASK/tips/NN_LABEL/ holds the files of
// WriteProfileAnalysis; per tip, OUT/tips/NN_LABEL/ holds the ensembles
// (cC/ensemble/) and the top-level tables; OUT/tip_sweep.csv joins them.
#ifndef GELNET_EXPERIMENT_TIP_SWEEP_H_
#define GELNET_EXPERIMENT_TIP_SWEEP_H_

#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "experiment/config.h"
#include "experiment/tasks.h"

namespace gelnet {

// "03_paraboloid_r2": the sweep index (two digits) and what the tip is:
// none, running_average_w<width>, paraboloid_r<radius>,
// cone_r<radius>_a<half_angle>, file_<file stem>.
std::string TipDirectoryName(const TipOptions& tip, int index);

// Analyses the extracted surface of one task with every tip of config.tips
// (AnalyzeSurface with config.analysis and that tip) and writes
// task_dir/tips/NN_LABEL/. Nothing when config.tips is empty.
void WriteTaskTipSweep(const std::string& task_dir,
                       const HeightProfile& extracted_surface,
                       const ExperimentConfig& config);

// The same for the surface h(x, y) of a 3D task: AnalyzeSurfaceImage with
// config.analysis and each tip, written by WriteSurfaceImageAnalysis to
// task_dir/tips/NN_LABEL/ (its y/ the analysis along y).
void WriteTaskTipSweepImage(const std::string& task_dir,
                            const HeightImage& surface,
                            const ExperimentConfig& config,
                            double vacancy_concentration);

// For every tip of config.tips: the ensemble of each concentration over the
// tasks in `complete_by_concentration` (task indices into `tasks`), written
// to OUT/tips/NN_LABEL/cC/ensemble/, the tables hurst_table.csv,
// saturation.csv, crossover.csv in OUT/tips/NN_LABEL/, and OUT/tip_sweep.csv:
// one row per (tip, concentration) with columns tip, shape, radius,
// half_angle, width, then those of the three tables. `task_root` is where
// the tasks' directories are (the run's output directory). Throws
// std::runtime_error naming a file that cannot be read. In 3D the ensembles
// are those along x (the files of task_dir/tips/NN_LABEL/ itself).
void CollectTipSweep(
    const ExperimentConfig& config, const std::string& out_dir,
    const std::string& task_root, const std::vector<ExperimentTask>& tasks,
    const std::vector<std::vector<int>>& complete_by_concentration);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_TIP_SWEEP_H_
