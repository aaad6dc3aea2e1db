// After an error the macro still defines the scheme type (a stub), so code that names it adds no
// errors of its own: only the scheme's own error is reported.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force * c0;
        d(x)/dt = u;
    }
}

fn check_2d(_scheme: Option<Bad>) {}
fn check_3d(_scheme: &[Bad<3>]) {}

fn main() {
    check_2d(None);
    check_3d(&[]);
}
