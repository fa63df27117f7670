// Decides Appendix C.1 of the thesis through the installed srs::core.
#include <iostream>
#include <srs/decision/scene_decision.hpp>
#include <srs/parameters.hpp>

int main() {
    srs::MatchStatisticRow row;
    row.referenceId = "Nat2_4";
    row.nPercent = 45.0;
    row.rho = {1.0, 1.0, 0.68};
    row.tau = {0.98, 0.98, 0.67};
    const srs::Parameters parameters;
    const auto trace = srs::decideScene({row}, parameters.decision);
    std::cout << (trace.accepted() ? "ACCEPT" : "REJECT") << '\n';
    return trace.accepted() ? 0 : 1;
}
