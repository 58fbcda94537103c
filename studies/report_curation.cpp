#include "studies/report_curation.h"

#include <map>

namespace eulerlab {

const std::vector<std::string>& key_figures(const std::string& study) {
    static const std::map<std::string, std::vector<std::string>> table{
        {"stability",
         {"observed_order_book_drag", "observed_order_heun_drag", "observed_order_rk4_drag",
          "observed_order_points_rk4_drag", "error_constant_book_drag", "error_constant_rk4_drag",
          "symplectic_over_euler_measured", "drag_bounce_slope_rk4_discrete", "drag_bounce_slope_rk4_swept",
          "drag_bounce_order_heun_split", "drag_bounce_order_rk4_split", "float_floor_dt_book",
          "stability_limit_predicted_book", "stability_limit_ratio_book", "stability_blowup_ratio_book",
          "book_bounded_window_start", "book_bounded_window_end", "relative_wind_limit_book",
          "reference_error_estimate_max"}},
        {"cost",
         {"dt_at_cheapest_1mm_rk4", "work_at_cheapest_1mm_rk4", "time_at_cheapest_1mm_rk4_measured_s",
          "error_at_cheapest_1mm_rk4", "work_ratio_rk4_vs_book", "time_ratio_rk4_vs_book_measured_ratio",
          "reference_rhs_evals_per_particle_second_rtol_1e_10", "bounce_dt_at_1mm_heun_split",
          "bounce_dt_at_1mm_rk4_split", "effect_time_ratio_obstacles_measured_ratio",
          "absent_effect_time_ratio_measured_ratio"}},
        {"tunnelling",
         {"discrete_onset_ratio_head_on", "discrete_tunnel_fraction_ratio5", "beam_miss_1pct_step_ratio",
          "beam_miss_0_1pct_step_ratio", "swept_tunnel_fraction_max", "book_text_rim_tunnels",
          "book_text_max_obstacle_penetration"}},
        {"restitution",
         {"ground_ratio_max_error_force", "ground_arc_ratio_max_error_force", "obstacle_m100_shortfall_max",
          "energy_e1_book_discrete_force_max", "energy_e1_heun_split_impulse_max", "energy_e1_rk4_split_impulse_max",
          "resting_jitter_force", "resting_offset_impulse", "zeno_rest_time_error_split_rk4"}},
        {"tuning",
         {"recommended_dt_book_text_1m", "recommended_cost_book_text_1m", "recommended_dt_book_text_0p1m",
          "recommended_dt_book_code_1m", "best_error_double_book_code", "best_error_float_book_code",
          "best_error_split_double_book_code", "reference_cost_book_code"}},
    };
    static const std::vector<std::string> none;
    const auto it = table.find(study);
    return it == table.end() ? none : it->second;
}

}  // namespace eulerlab
