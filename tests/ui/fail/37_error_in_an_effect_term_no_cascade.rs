// An effect whose term has an error still exists: `always:` naming it adds no
// `no effect` error.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j) * c0;
        effect gravity: d(u)/dt += body_force;
        always: continuity, gravity;
        d(x)/dt = u;
    }
}

fn main() {}
