//! Method of multiple scales on paper eq. (7) (paper §4): nonlinearity of the normal modes in the
//! one-mode projection (eqs. 23–27) and in the full modal basis (eqs. 9–22).

pub mod full_basis;
pub mod check;
pub mod one_mode;
pub mod primary;
pub mod two_to_one;

pub use full_basis::{full_basis_gamma, FullBasisGamma};
pub use one_mode::{gamma_eq27, one_mode_coefficients, GammaSplit, ModalCoefficients};
