// A block checked for 2D only has no 3D scheme: naming `Paper2d::<3>` is a compile error
// that names the dimension, not a run with 2D constants.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Paper2d {
        kernel: wendland_c2;
        dimensions: 2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

fn main() {
    let _in_2d = Paper2d::<2>::new(0.01, Paper2dParams { c0: 20.0, rho0: 1000.0 });
    let _in_3d = Paper2d::<3>::new(0.01, Paper2dParams { c0: 20.0, rho0: 1000.0 });
}
