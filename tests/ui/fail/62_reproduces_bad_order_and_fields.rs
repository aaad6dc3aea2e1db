// `reproduces` names an order (`constant`, `linear`) and an evolved field: an unknown order,
// a pressure the equation of state gives, a computed field and an unknown field are each an
// error on their token, all reported together.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s, grad_rho: vec kg/m^4;
        p = c0 * c0 * (rho - rho0);
        grad_rho = sum_j((rho_j - rho_i) * gradW_ij * V_j);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j) + 0 * grad_rho_i / rho_i * c0 * c0 / rho0;
        d(x)/dt = u;
        reproduces: quadratic(u) in continuity;
        reproduces: constant(p) in pressure;
        reproduces: linear(grad_rho) in pressure;
        reproduces: linear(rhoo) in continuity;
    }
}

fn main() {}
