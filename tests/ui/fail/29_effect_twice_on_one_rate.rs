// The same effect tagging two terms of one rate: the two would be summed (a doubled
// viscosity nobody notices), so the second is refused on its effect name. An effect may act
// on several fields (`damping` here on two rates is fine).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, k: s^-1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect viscosity: d(u)/dt += nu / rho_i * sum_j((rho_i + rho_j) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * (u_j - u_i) * V_j);
        effect viscosity: d(u)/dt += nu / rho_i * sum_j((rho_i + rho_j) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * (u_j - u_i) * V_j);
        effect damping: d(rho)/dt += -k * (rho_i - rho0);
        effect damping: d(u)/dt += -k * u_i;
        d(x)/dt = u;
        always: continuity, pressure;
    }
}

fn main() {}
