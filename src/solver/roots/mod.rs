//! Roots of functions of one variable in an interval: polynomials of degree at most four,
//! monotone functions with a known slope, and functions known through sample points.
//!
//! # Polynomials ([`roots_in`])
//! A quartic is solved first by Ferrari's closed form (`quartic::quartic_in`): its
//! resolvent cubic's largest root splits it into two quadratics, whose real roots, each
//! taken to rounding by Newton's method on the quartic itself, are the candidates. It is
//! trusted only where its roots are well apart and no point between them comes near zero;
//! otherwise the general method runs (`poly::roots_rec`). That method is exact in
//! structure and bounded in cost: the critical points of the polynomial (the roots of its
//! derivative: of a quartic's cubic in closed form, each taken one Newton step further,
//! and of a cubic's quadratic likewise) split the interval into pieces on which the
//! polynomial is monotone; each piece holds at most one root, which a safeguarded Newton
//! iteration (bisection whenever Newton leaves the bracket) finds in at most
//! [`MAX_ITERATIONS`] steps. A critical point at which the polynomial is zero up to
//! rounding is a double root and is reported as such. No root in the interval is missed,
//! whatever the conditioning; close pairs of roots are separated by their critical point.
//!
//! # Monotone functions ([`monotone_root`])
//! The same safeguarded Newton iteration for any function that is monotone on a bracket
//! of a sign change and has a known slope (step 1's crossing equation, step 2's cruise
//! equation).
//!
//! # Sampled functions ([`scan`])
//! Step 2's displacement equations, through their values at fixed sample points: sign
//! changes refined by the monotone search or by Illinois steps, the edge of the function's
//! domain between two samples, the closest sample for a tangency; every root offered to
//! the caller's check.
//!
//! [`MAX_ITERATIONS`]: crate::bounds::MAX_ITERATIONS

mod eval;
mod monotone;
mod poly;
mod quartic;
mod sampled;

use super::R;
use crate::bounds::MAX_ROOTS;

pub(crate) use monotone::{converged, monotone_root, monotone_root_from};
pub(crate) use poly::{quadratic, roots_in};
pub(crate) use sampled::scan;

/// The roots found, in no particular order; a near-double root may appear more than once.
pub(crate) type Roots = heapless::Vec<R, MAX_ROOTS>;
