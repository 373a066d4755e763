// The error budget of a campaign's table (issue 12): the concentration axis the fits use and
// the systematic errors of mu_r, measured in the campaign's own runs or by comparison with
// other campaigns of the same system, carried into the fitted parameters.
//
// Concentration axis. `effective` (the default): c_eff = N_p pi R_h^2 / L^2 from the Gibbs
// radius R_h of the measured fluid density around the discs (src/run/README.md, "What c
// means"). A row whose runs have no bulk region to measure R_h against (dense lattices) takes
// c times the ratio c_eff / c of the nearest row below it that has one (R_h - R_ring is a
// property of the disc and the fluid at this N, 0.43-0.46 a at c = 0.1-0.3), with that row's
// relative error; the note says so. `nominal`: c = N_p pi R^2 / L^2 as the paper.
// The fits' sigma includes the x-error: sigma^2 = stderr(mu_r)^2 + (dmu_r/dc * stderr(c))^2,
// the slope from the table's neighbouring rows (effective-variance method).
//
// Systematics, per row, each a signed shift of mu_r (absolute, dimensionless):
//   definition  mu_r(profile curvature) - mu_r(eq. 5), same windows;
//   window      mu_r (mu_2nd half - mu_1st half) / (2 mu_s): a drift left in the windows;
//   <kind>      from `fit.systematics.<kind>: [campaign, ...]`: the other campaign's mu_r against
//               this one's, interpolated (log-linearly on the fit axis) at the other's concentration:
//               shift/mu_r = mu_r,other / mu_r,this - 1, itself linearly interpolated on the axis
//               between the compared points, through 0 at c = 0 (mu_r = 1 there by definition),
//               constant beyond the last compared point; with several campaigns of one kind the
//               largest |shift| at each row.
// The measured |shift| estimates the systematic; its own noise is not subtracted (E[shift^2] =
// delta^2 + sigma^2: the magnitude covers the check's noise on average), and its stderr is
// reported beside it. syst_total is the quadrature sum over the kinds.
// Parameters: each kind's shifts are applied to the fit data (fully correlated across c) and
// the model refitted; the parameter's systematic is the quadrature sum of its changes.
// `fit.comparisons.<kind>` compares the same way but stays out of the budget (lattice against
// packed placements: another ensemble, not an error of this one).
#pragma once

#include <suspension/campaign/scene.hpp>

#include <string>
#include <vector>

namespace suspension::h5 {
class File;
}

namespace suspension::campaign {

struct CampaignTable;

// One systematic of one row.
struct Systematic {
  std::string kind;
  double shift = 0;   // signed, mu_r units
  double stderr_ = 0; // of the shift (NaN: not known)
};

// A comparison with another campaign, point by point on this campaign's fit axis.
struct Comparison {
  std::string kind, campaign, method;
  bool in_budget = false;
  std::vector<double> c, axis, mu_r, mu_r_stderr;   // the other campaign's rows (c > 0)
  std::vector<double> ratio_minus_one, ratio_stderr; // against this campaign's mu_r at `axis`
  std::string problem;                               // why there are no points
};

// The fit axis of a table given per row as nominal c, measured c_eff and its stderr (NaN: not
// measured): values, stderrs and a note per row (empty: measured or nominal).
struct AxisValues {
  std::vector<double> value, stderr_;
  std::vector<std::string> note;
};
AxisValues concentration_axis_values(const std::vector<double>& c, const std::vector<double>& c_eff,
                                     const std::vector<double>& c_eff_stderr, bool effective);

// Fill each method's rows' fit axis, slopes and in-campaign systematics (definition, window).
void fill_axis_and_internal_systematics(const CampaignScene& scene, CampaignTable& table);
// Read the campaigns named in fit.systematics / fit.comparisons (NAME.h5 in the output
// directory; a missing one is a Comparison with a problem, not an error), compare, and add the
// budget kinds to every row; syst_total is recomputed.
void apply_comparisons(const CampaignScene& scene, CampaignTable& table);
// Each fit's parameter_systematic from refits with each kind's shifts.
void fit_parameter_systematics(const CampaignScene& scene, CampaignTable& table);

struct MethodTable;
// NAME.h5: per method /methods/<m>/table/{c_fit, c_fit_stderr, syst_<kind>, syst_<kind>_stderr}
// (with units and how each was measured), /comparisons/<kind>/<campaign>/<method>/...
void write_budget(h5::File& f, const CampaignScene& scene, const CampaignTable& table);
// The budget as text: per method and c the statistical error and each systematic, relative;
// the comparisons point by point.
std::string budget_report(const CampaignTable& table);
// The systematic kinds of a table in column order: definition, window, then fit.systematics.
std::vector<std::string> systematic_kinds(const CampaignScene& scene);

}  // namespace suspension::campaign
