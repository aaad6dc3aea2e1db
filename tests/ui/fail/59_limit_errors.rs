// A time-step limit is a run constant in its kind's unit: an unknown kind lists the known
// ones, a particle value and a wrong unit are errors on the expression, and each kind is set
// once. All four are reported.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += nu * 8 / rho_i * sum_j(rho0 * dot(u_j - u_i, dx_ij) / r2_ij * gradW_ij * V_j);
        d(x)/dt = u;
        limit viscus: nu;
        limit viscous: nu * rho_i / rho0;
        limit viscous: nu / h;
        limit viscous: nu;
        limit viscous: 2 * nu;
    }
}

fn main() {}
