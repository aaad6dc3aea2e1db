// The free surface (`surface_i`, `normal_i`) is what the runtime detects once a step is
// taken, for each particle's own row: a rate term cannot read it, an `after_step` update
// can, but only at `i` (not a neighbour's `surface_j`, nor the difference `normal_ij`).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j) * surface_i;
        d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j) + c0 * c0 / h * normal;
        d(x)/dt = u;
        effect aware: after_step x += -4 * h * h * select(surface_i > 1.5, 0, 1) * sum_j(surface_j * gradW_ij * V_j);
        effect tangential: after_step x += h * h * sum_j(dot(normal_ij, dx_ij) * gradW_ij * V_j) + dp * normal_i;
        exclusive: aware, tangential;
    }
}

fn main() {}
