// The studies, in the order of DESIGN.md §4 and of the report.
#include "studies/study.h"
#include "studies/stability.h"
#include "studies/cost.h"
#include "studies/tunnelling.h"
#include "studies/restitution.h"
#include "studies/tuning.h"

namespace eulerlab {

const std::vector<StudyInfo>& all_studies() {
    static const std::vector<StudyInfo> studies = {
        {"stability", "Stability and convergence", &run_stability_study},
        {"cost", "Accuracy against cost", &run_cost_study},
        {"tunnelling", "Tunnelling through obstacles", &run_tunnelling_study},
        {"restitution", "Restitution, bounces and resting contact", &run_restitution_study},
        {"tuning", "Tuning: integrator, dt and cost for a tolerance", &run_tuning_study},
    };
    return studies;
}

}  // namespace eulerlab
