// After an error, every item of the generated API is still there (the stub is the emitter's
// own output with empty constants): the effect table and selection, the parameter names and
// `from_fn`, the declarations and the stages. Only the scheme's own error is reported.
use sph::runtime::Scheme;
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j) * c0;
        d(x)/dt = u;
    }
}

fn main() {
    let params = BadParams::<2>::from_fn(|n| (n == "c0").then_some(20.0)).unwrap();
    println!("{:?} {:?}", BadParams::<2>::NAMES, Bad::<2>::EFFECTS.default_set());
    let s = Bad::<2>::new(0.01, params).with_effects(&["continuity"]).unwrap();
    let set = s.effects();
    let s = s.with_effect_set(set).unwrap();
    println!("{} {:?}", s.is_specialised(), Bad::<2>::VARIANTS);
    println!("{:?} {:?} {:?}", Bad::<2>::CONSERVES, Bad::<2>::STAGES, Bad::<2>::KERNEL);
    let boxed: Box<dyn Scheme<2>> = Box::new(s);
    println!("{:?} {:?}", boxed.conserves(), boxed.stages().len());
}
