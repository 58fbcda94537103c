#include "studies/report_captions.h"

#include <map>
#include <stdexcept>

namespace eulerlab {

namespace {

// Numbers never appear here: a caption says where to look, the findings and tables give
// the measured values.
const std::map<std::string, Caption>& captions() {
    static const std::map<std::string, Caption> table{
        {"figures/book-text-frames.png",
         {"The text preset at t = 0, 5, 8 and 30 s in world coordinates: ground line, the 15 obstacles, the particles.",
          "The block falls, strikes the upper obstacles and splashes sideways; by 30 s nearly every particle lies on "
          "the ground, spread to the right by the text's 10 m/s wind."}},
        {"figures/book-code-frames.png",
         {"The code preset (the published program) at t = 0, 5, 8 and 30 s, drawn like the chapter's Figures 8-1 "
          "to 8-4.",
          "With the code's weak wind the block falls almost straight down; with restitution 0.2 and the 1 m "
          "collision tolerance the particles come to rest on the obstacles' upper sides and on the ground."}},
        {"figures/compare-book-text.png",
         {"Left: height of four particles against time, the book's run as points over the reference's line. Right: "
          "each particle's position error against time, with 10x the reference's own error estimate dashed.",
          "Before the first contact the error grows smoothly (the scheme's first-order drift in the fall); each "
          "contact makes it jump, and it keeps growing (the scene is chaotic), far above the reference's own "
          "error."}},
        {"figures/compare-book-code.png",
         {"As above for the code preset: heights (points: book, lines: reference) and position errors of four "
          "particles.",
          "In the long fall the error levels off at the drift of the first-order scheme at terminal speed; at the "
          "first contacts it jumps up or down, and a particle resting on the ground oscillates about the "
          "reference."}},

        {"figures/compare-book-text-distribution.png",
         {"Book against reference as distributions over the particles (text preset): empirical CDFs of the final x, "
          "of the impacts per particle, and of the impacts approaching at 2 g dt or faster, each with its "
          "two-sample Kolmogorov-Smirnov distance.",
          "Where single trajectories part after a few seconds, the crowd can still agree: compare the distance D "
          "with its 5 % critical value in each panel title."}},
        {"figures/compare-book-code-distribution.png",
         {"The same distributions for the code preset.",
          "The count of all impacts differs most: the book's resting particles keep touching at about g dt; the "
          "count of fast impacts shows whether the bounces themselves agree."}},
        {"stability/stability-error-drag.png",
         {"Largest position error against dt for every integrator on the drag fall, measured against its closed "
          "form (top, log-log): asymptotic points circled, fitted lines drawn thick, dashed guides of orders 1, 2 "
          "and 4; below, the local slope between neighbouring points.",
          "The slopes: 1 for the Euler family, 2 for Heun, 4 for RK4 down to the round-off floor (dashed grey). Five "
          "methods lie on two lines: the book's scheme, semi-implicit Euler and the substeps coincide exactly, "
          "explicit Euler and implicit drag nearly (the title says how close)."}},
        {"stability/stability-error-free.png",
         {"Largest position error against dt on the free fall without drag, against its closed form, with the "
          "local slopes below.",
          "Heun and RK4 are exact for constant acceleration: their points sit at the round-off floor (triangles, "
          "drawn at it), while the five Euler-type schemes coincide at slope 1."}},
        {"stability/stability-error-impact.png",
         {"Error against dt through one impact with the ground, discrete contacts, against the reference.",
          "Every integrator, RK4 included, follows slope 1 overall (against the order guides): a contact resolved at "
          "a step boundary costs O(dt). The local slopes scatter widely because the phase of the contact within "
          "its step changes from one dt to the next."}},
        {"stability/stability-error-impact_swept.png",
         {"Error against dt through one impact with swept contacts.",
          "Still slope 1 for every integrator: the swept test finds the contact point but throws away the rest of "
          "the step's motion."}},
        {"stability/stability-error-impact_split.png",
         {"Error against dt through one impact with split contacts (the step cut at the contact time).",
          "Each integrator keeps its own order through the impact; Heun and RK4 stay at the floor without drag."}},
        {"stability/stability-error-drag_bounce.png",
         {"Error against dt for a 10 m drop with drag and a sideways speed, e = 0.6, three bounces, discrete "
          "contacts.",
          "The lines run together at slope 1 overall: the impacts, not the integrator, set the error; the local "
          "slopes scatter with the phase of each contact in its step."}},
        {"stability/stability-error-drag_bounce_swept.png",
         {"The bouncing drop with drag, swept contacts.", "Slope 1 again for every integrator."}},
        {"stability/stability-error-drag_bounce_split.png",
         {"The bouncing drop with drag, split contacts.",
          "Local slopes 2 (Heun) and 4 (RK4) come back, down to the reference's floor: what a higher order buys "
          "in a scene with bounces."}},
        {"stability/stability-adaptive.png",
         {"The adaptive step-doubling integrator: largest error against its tolerance run.adaptive_atol, per scene.",
          "The error falls with the tolerance at a slope of about one half on every scene (it bounds each step's "
          "local error, not the error at the end), and levels off at the loosest tolerances, where the outer step "
          "itself already passes the test."}},
        {"stability/stability-float.png",
         {"The book's scheme and semi-implicit Euler in float and double on the drag fall: error against dt, with "
          "the float round-off bound dashed.",
          "Float stops improving where the truncation error meets the round-off bound; double goes on."}},
        {"stability/stability-bifurcation.png",
         {"Bifurcation diagram of the book's scheme on the smoke in the book's wind, from rest: the velocity along "
          "the equilibrium direction over v_eq after the transient, for every dt of the scan; crosses at the top "
          "mark runs that diverged.",
          "One branch up to the linear limit m/(k v_eq) (dashed), then period doubling and a bounded chaotic band, "
          "divergence from rest (dotted), a narrow window where runs are bounded again (shaded), and divergence "
          "at the book's dt = 0.1 s."}},
        {"stability/stability-function.png",
         {"Real-axis stability functions |R(z)| of explicit Euler (the book's semi-implicit Euler has the same "
          "velocity update), Heun and RK4, with the smoke's z = -2 k v_eq dt/m marked at the book's dt.",
          "A perturbation grows where |R| > 1 (above the dashed line): the smoke in the book's wind sits far left "
          "of every scheme's interval, while in still air or the relative wind it sits inside them."}},
        {"stability/stability-limit.png",
         {"Smoke stability limits from the scan over dt, over the linear prediction dt* = m/(k v_eq), per "
          "integrator: where the equilibrium stops decaying in the book's wind and in still air, and the first dt "
          "at which a run from rest diverges.",
          "The equilibrium bars sit at 1: the linear analysis predicts the limit exactly. Divergence from rest "
          "comes later (the third bar): between the two the speed swings without diverging."}},
        {"stability/stability-smoke_wind.png",
         {"Smoke (1 g, 5 cm) in the book's 10 m/s wind from rest: speed over the equilibrium speed against time, "
          "per integrator at dt = 0.1 s and 1 s.",
          "Lines that stop went unstable; implicit drag and drag-limited substeps stay at 1."}},
        {"stability/stability-smoke_thrown.png",
         {"Smoke thrown at 20 m/s in still air: speed over the terminal speed against time.",
          "The explicit schemes overshoot and diverge at the book's dt; the stable options settle at the terminal "
          "speed."}},

        {"cost/cost-work.png",
         {"Work-precision on the drag fall: largest error against counted work per particle per simulated second "
          "(the cost model's work units, the same on any machine), every integrator at every dt and the reference "
          "at every tolerance, in two panels on the same axes (first-order schemes; higher order, adaptive and the "
          "reference), with the Pareto front over all methods in both.",
          "Lower left is better: for a target error, the cheapest method is the leftmost point under the target "
          "line. The book's scheme, semi-implicit Euler and the substepped variant lie almost on one line."}},
        {"cost/cost-cpu-measured.png",
         {"Measured: the same runs against measured CPU time per particle per simulated second (the minimum of the "
          "repetitions); this figure changes from run to run with the machine and its load, the others do not.",
          "Against CPU time the simple first-order schemes sit further left of RK4 than in counted work: a bare "
          "drag-fall step costs less than the cost model's fixed price of a particle-step. No decision is taken "
          "on this figure."}},
        {"cost/cost-evals.png",
         {"The same runs with right-hand-side (force) evaluations per particle per simulated second on the x axis "
          "instead of counted work.",
          "Against evaluations the reference is the leftmost at every accuracy; against counted work it is not, "
          "because "
          "each of its evaluations carries the solver's work. On the left, lines that share their evaluations and "
          "errors lie on top of each other (the book's scheme, semi-implicit Euler and the substeps; explicit Euler "
          "and implicit drag)."}},
        {"cost/cost-bounce.png",
         {"Work-precision through impacts (drops with drag onto the ground, e = 0.6): error against counted work "
          "(the cost model) per integrator, one panel per contact mode on common axes.",
          "With discrete and swept contacts every integrator runs at slope 1 and none reaches the target; with "
          "split contacts Heun and RK4 fall steeply below it."}},
        {"cost/cost-presets.png",
         {"Work-precision on the two presets (their first particles over 30 s, double): largest error against the "
          "reference of the same contact law, over counted work (the cost model), for the book's scheme, "
          "semi-implicit Euler, Heun and "
          "RK4 (colours) with discrete, swept and split contacts (line styles).",
          "On book-text, split contacts with Heun and RK4 fall orders of magnitude below every other line; on "
          "book-code, with its 1 m overlap shell, no integrator or contact mode stands out: the lines bunch "
          "together and fall at about first order."}},
        {"cost/cost-effects-measured.png",
         {"Measured: left, CPU time per particle-step of the book-code preset with effects added one at a time; "
          "right, the time with an effect absent over the time with it present but idle. Measured time: the bars "
          "change from run to run.",
          "Right panel below 1: an effect left out of the scene is never computed."}},

        {"tunnelling/tunnelling-ratio.png",
         {"Share of particles that pass through an obstacle without a response, against the step ratio v dt / (2R), "
          "measured (points) and predicted from the chord geometry (lines), discrete and swept.",
          "Discrete collisions start to tunnel at (R + r)/(2R); swept collisions never do."}},
        {"tunnelling/tunnelling-impact.png",
         {"Tunnel fraction against the impact parameter b / (R + r) at three speeds.",
          "Glancing passes (large b) tunnel first: the chord is short there, so a head-on bound on v dt is not "
          "enough."}},

        {"restitution/restitution-ratio.png",
         {"Measured restitution minus nominal e for the ground (left) and an obstacle (right), every dt and phase.",
          "The event ratio is e to round-off; against the obstacle of finite mass it falls short by "
          "(1 + e)/(1 + m/M) - 1."}},
        {"restitution/restitution-dt.png",
         {"Error of the first impact's rebound against dt: the event ratio and the speed ratio of the arcs before "
          "and after, with the guide line |g| dt / (2V).",
          "The event is exact; the arcs distort at O(dt)."}},
        {"restitution/restitution-phase.png",
         {"Rebound of the first bounce against the phase of the impact within its step.",
          "The arcs' ratio depends on where in the step the contact falls; the event ratio does not."}},
        {"restitution/restitution-bounces.png",
         {"Rebound heights against bounce number for e = 0.6 and 0.9 at two dt, with the ideal H e^(2n).",
          "Heights follow e^(2n) at small dt and depart from it at the book's dt."}},
        {"restitution/restitution-zeno.png",
         {"Time to rest of a 10 m drop over the Zeno time t1 (1 + e)/(1 - e), against e.",
          "The ideal ball under the same rest rule is the reference line; missing points never came to rest."}},
        {"restitution/restitution-resting.png",
         {"A ball resting on the ground at dt = 0.1 s: its height above the contact line and its vertical speed at "
          "step ends, per response.",
          "The force response jitters; the impulse response sits below the contact line with a constant vy."}},
        {"restitution/restitution-energy.png",
         {"Energy at e = 1 over about 100 bounces, the impact at 16 phases of the step: median with min ... max "
          "(left) and the largest change (right, log scale), per integrator, contact mode and response.",
          "Split contacts with Heun and RK4 sit at round-off; everything else drifts by tens of per cent."}},

        {"tuning/tuning-book-text.png",
         {"Largest error against dt on the text preset for every candidate integrator (colours) and contact mode "
          "(line styles), in float and double, with the recommended setting per tolerance starred.",
          "The star is the cheapest point under each tolerance line."}},
        {"tuning/tuning-book-code.png",
         {"As above for the code preset.",
          "Most settings level off near 1 m, the size of the book code's collision tolerance (contact on the shell, "
          "then moved in to touching); only a few, split contacts with Heun among them, get well below it."}},
    };
    return table;
}

std::string study_of(const std::string& plot) { return plot.substr(0, plot.find('/')); }

}  // namespace

const Caption& caption_for(const std::string& plot) {
    const auto& t = captions();
    const auto it = t.find(plot);
    if (it == t.end()) throw std::logic_error(plot + ": the plot has no caption (studies/report_captions.cpp)");
    return it->second;
}

std::string redraw_command(const std::string& plot, bool quick) {
    const std::string q = quick ? " --quick" : "";
    const std::string study = study_of(plot);
    if (study == "figures") {
        if (plot.find("/compare-") != std::string::npos) {
            std::string preset = plot.substr(plot.find("compare-") + 8);
            preset = preset.substr(0, preset.find_first_of("-.", 5));  // book-text, book-code
            const bool dist = plot.find("-distribution") != std::string::npos;
            return "eulerlab compare scenes/" + preset + ".toml" +
                   (dist ? " --growth --dist-plot PREFIX" : " --plot PREFIX") + " (or eulerlab report" + q + ")";
        }
        return "eulerlab report" + q + " (the frames)";
    }
    return "eulerlab study " + study + q + " --out reports";
}

}  // namespace eulerlab
