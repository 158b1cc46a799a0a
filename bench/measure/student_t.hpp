#pragma once
// Student's t distribution, for the few visits of a run and the few runs a
// history holds: a ratio's interval over visits, the across-run interval and
// the step test of the change-point scan have visits - 1 or runs - 1 degrees
// of freedom, where the normal is far too narrow (t at 95% with 2 d.f. is
// 4.30, not 1.96).
namespace litbench {

// P(|T| >= |t|) for T ~ t(df), df > 0: the regularized incomplete beta
// I_{df/(df+t^2)}(df/2, 1/2), by its continued fraction (Numerical Recipes, 6.4).
double student_t_two_sided_p(double t, double df);

// The t with P(|T| >= t) = 1 - confidence (2.776 for 95% at 4 d.f.).
double student_t_quantile(double confidence, double df);

}  // namespace litbench
