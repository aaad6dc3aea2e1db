// After an error, code that builds and drives the scheme as a working one would (its params
// struct, `new`, `with_kernel`, `dp_drho`, `PLAN`, `Clone`, `Debug`, the runtime's `Scheme`
// trait) adds no errors of its own: only the scheme's own error is reported.
use sph::runtime::Scheme;
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, g: vec m/s^2;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += g * c0;
        d(x)/dt = u;
    }
}

fn main() {
    let params = BadParams::<2> {
        c0: 20.0,
        rho0: 1000.0,
        g: sph::runtime::Vector::zeros(),
    };
    let s = Bad::<2>::new(0.01, params);
    let t = Bad::with_kernel(s.kernel(), params);
    println!("{:?} {} {}", t.clone(), s.dp_drho(1000.0), Bad::<2>::PLAN);
    let boxed: Box<dyn Scheme<2>> = Box::new(s);
    let _ = boxed.pressure(1000.0);
}
