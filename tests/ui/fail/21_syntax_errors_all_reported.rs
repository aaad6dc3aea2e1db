// Every item's syntax error is reported, not only the first.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: quintic;
        param c0: m/s rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt = rho_i / h * c0;
        d(rho)/dt += rho_i % 2;
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
