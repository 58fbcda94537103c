// The studies, in the order of DESIGN.md §4 and of the report.
#include "studies/study.h"

namespace eulerlab {

const std::vector<StudyInfo>& all_studies() {
    static const std::vector<StudyInfo> studies = {
    };
    return studies;
}

}  // namespace eulerlab
