//! A plain WCSPH dam break, written by hand as a competent engineer would write one without a
//! compiler: the baseline the generated solver is timed against (`cargo bench --bench
//! baseline`), per step and per simulated second, at the accuracy both reach on Martin &
//! Moyce's surge front (`tests/suite/plain_baseline.rs`).
//!
//! The scene is `scenes/dam_break.toml`'s: a square column `a x a` (`a = 0.1 m`) against the
//! left wall of a tank `5a` long, `resolution` particles across the column, `h = 1.3 dx`,
//! `c0 = 20 m/s`, `g = 9.81 m/s²`. The method is the textbook one (Monaghan 1994, as in
//! DualSPHysics' defaults):
//!
//! ```text
//! W(r, h)   = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1),  q = r/h < 2      (Wendland C2, 2D)
//! grad_i W  = -35/(4 pi h^4) (1 - q/2)^3 x_ij,     x_ij = x_i - x_j
//! drho_i/dt = sum_j m (u_i - u_j) . grad_i W                       (walls too: DBC)
//! du_i/dt   = -sum_j m (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W + g
//! Pi_ij     = -alpha c0 mu_ij / rho_ij,  mu_ij = h u_ij.x_ij/(r^2 + 0.01 h^2) when u_ij.x_ij < 0
//! p         = c0^2 rho0/7 ((rho/rho0)^7 - 1)                       (Tait)
//! ```
//!
//! Walls are dynamic boundary particles (Crespo et al. 2007): three layers outside the tank
//! that take part in the sums and follow the continuity equation, but never move (their
//! density kept at least `rho0`). Time stepping is the Verlet scheme of DualSPHysics (one
//! evaluation per step): `u^{n+1} = u^{n-1} + 2 dt a^n`, `rho^{n+1} = rho^{n-1} + 2 dt
//! drho^n`, `x^{n+1} = x^n + dt u^n + dt²/2 a^n`, with an Euler step every 40 steps that
//! couples the even and odd steps again, at a fixed `dt = 0.2 h / c0` (DualSPHysics' CFL
//! number; the generated solver's adaptive step is at most `0.25 h / c0`). Symplectic Euler
//! with the density from the old velocity, the first try, is unstable (the acoustic pair
//! `rho' = -rho div u`, `u' = -c² grad rho / rho` integrated forward): it blew up by T = 0.5.
//!
//! What makes it fast: the particles are renumbered in cell order every step by a counting
//! sort that permutes all arrays into buffers kept between steps (so a cell's particles are
//! contiguous and neighbours are close in memory); one fused pass computes both rates with
//! no stored pair list, each pair once (a cell with itself and four of its eight
//! neighbours), its terms added to both particles. It is serial, as the benchmark runs it:
//! the symmetric scatter halves the kernel evaluations, and parallel code would need
//! colouring or per-thread buffers.

/// The dam break's constants.
const A: f64 = 0.1;
const RHO0: f64 = 1000.0;
const C0: f64 = 20.0;
const G: f64 = 9.81;
const ALPHA: f64 = 0.02;
const LAYERS: i64 = 3;
/// `dt = CFL h / c0`.
const CFL: f64 = 0.2;
/// Every this many steps the Verlet scheme takes an Euler step, which couples its even and
/// odd steps again (DualSPHysics' `VerletSteps`, default 40).
const EULER_EVERY: u64 = 40;

/// A plain WCSPH dam break in flat arrays.
pub struct PlainDamBreak {
    pub dx: f64,
    pub h: f64,
    pub dt: f64,
    pub time: f64,
    pub steps: u64,
    x: Vec<[f64; 2]>,
    u: Vec<[f64; 2]>,
    rho: Vec<f64>,
    /// The previous step's velocity and density (the Verlet scheme's `n - 1`).
    u_old: Vec<[f64; 2]>,
    rho_old: Vec<f64>,
    p: Vec<f64>,
    wall: Vec<bool>,
    du: Vec<[f64; 2]>,
    drho: Vec<f64>,
    mass: f64,
    grid: Grid,
    cell_start: Vec<u32>,
    /// Buffers kept between steps: each particle's cell, the sort's cursor per cell, its
    /// order, and the arrays it permutes into.
    cells: Vec<u32>,
    scratch_cell: Vec<u32>,
    order: Vec<u32>,
    scratch_vectors: Vec<[f64; 2]>,
    scratch_scalars: Vec<f64>,
    scratch_flags: Vec<bool>,
}

/// The cell grid: lower corner, cell edge `2h`, cells per row and column.
#[derive(Clone, Copy)]
struct Grid {
    origin: [f64; 2],
    cell: f64,
    n_cells: [usize; 2],
}

impl Grid {
    /// The cell of `x`, clamped into the grid.
    fn cell_of(&self, x: &[f64; 2]) -> [usize; 2] {
        let mut c = [0; 2];
        for a in 0..2 {
            let k = ((x[a] - self.origin[a]) / self.cell).floor() as i64;
            c[a] = k.clamp(0, self.n_cells[a] as i64 - 1) as usize;
        }
        c
    }
}

fn tait(rho: f64) -> f64 {
    C0 * C0 * RHO0 / 7.0 * ((rho / RHO0).powi(7) - 1.0)
}

impl PlainDamBreak {
    /// The dam break with `resolution` particles across the column: the fluid at rest with
    /// its hydrostatic density, the walls at `rho0`.
    pub fn new(resolution: usize) -> Self {
        let dx = A / resolution as f64;
        let h = 1.3 * dx;
        let n = resolution as i64;
        let (nx, ny) = (5 * n, 2 * n);
        let mut x = Vec::new();
        let mut wall = Vec::new();
        let mut rho = Vec::new();
        let b = C0 * C0 * RHO0 / 7.0;
        for j in 0..n {
            for i in 0..n {
                let y = (j as f64 + 0.5) * dx;
                x.push([(i as f64 + 0.5) * dx, y]);
                wall.push(false);
                rho.push(RHO0 * (1.0 + RHO0 * G * (A - y) / b).powf(1.0 / 7.0));
            }
        }
        for j in -LAYERS..ny {
            for i in -LAYERS..nx + LAYERS {
                if (0..nx).contains(&i) && j >= 0 {
                    continue;
                }
                x.push([(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx]);
                wall.push(true);
                rho.push(RHO0);
            }
        }
        let count = x.len();
        let cell = 2.0 * h;
        let origin = [-(LAYERS as f64 + 1.0) * dx, -(LAYERS as f64 + 1.0) * dx];
        // The grid covers the tank and its walls; fluid thrown above it is binned into the
        // top row (clamped), which never separates two particles closer than a cell.
        let extent = [
            (nx + 2 * LAYERS + 2) as f64 * dx,
            (ny + LAYERS + 2) as f64 * dx,
        ];
        let n_cells = [
            (extent[0] / cell).ceil() as usize,
            (extent[1] / cell).ceil() as usize,
        ];
        let p = rho.iter().map(|&r| tait(r)).collect();
        Self {
            dx,
            h,
            dt: CFL * h / C0,
            time: 0.0,
            steps: 0,
            x,
            u: vec![[0.0; 2]; count],
            u_old: vec![[0.0; 2]; count],
            rho_old: rho.clone(),
            rho,
            p,
            wall,
            du: vec![[0.0; 2]; count],
            drho: vec![0.0; count],
            mass: RHO0 * dx * dx,
            grid: Grid {
                origin,
                cell,
                n_cells,
            },
            cell_start: Vec::new(),
            cells: Vec::new(),
            scratch_cell: Vec::new(),
            order: Vec::new(),
            scratch_vectors: Vec::new(),
            scratch_scalars: Vec::new(),
            scratch_flags: Vec::new(),
        }
    }

    /// Particles (fluid and wall).
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True when there are no particles (never).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Fluid particles.
    pub fn n_fluid(&self) -> usize {
        self.wall.iter().filter(|w| !**w).count()
    }

    /// `x_front / a`: the front particle's centre plus half a spacing, as
    /// [`crate::scenes::surge_front::SurgeFront::front`] measures it.
    pub fn front(&self) -> f64 {
        let xmax = (self.x.iter().zip(&self.wall))
            .filter(|(_, w)| !**w)
            .map(|(x, _)| x[0])
            .fold(f64::NEG_INFINITY, f64::max);
        (xmax + 0.5 * self.dx) / A
    }

    /// `T = t sqrt(g/a)`.
    pub fn dimensionless_time(&self) -> f64 {
        self.time * (G / A).sqrt()
    }

    /// Largest `|rho/rho0 - 1|` over the fluid, and whether every value is finite.
    pub fn density_deviation(&self) -> f64 {
        (self.rho.iter().zip(&self.wall))
            .filter(|(_, w)| !**w)
            .map(|(r, _)| (r / RHO0 - 1.0).abs())
            .fold(0.0, |m, d| if d.is_nan() { f64::NAN } else { m.max(d) })
    }

    /// Renumbers the particles in cell order (a counting sort that permutes every array).
    fn sort(&mut self) {
        let grid = self.grid;
        let nc = grid.n_cells[0] * grid.n_cells[1];
        let mut cells = std::mem::take(&mut self.cells);
        cells.clear();
        cells.extend(self.x.iter().map(|x| {
            let c = grid.cell_of(x);
            (c[1] * grid.n_cells[0] + c[0]) as u32
        }));
        self.cell_start.clear();
        self.cell_start.resize(nc + 1, 0);
        for &c in &cells {
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..nc {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.scratch_cell.clear();
        self.scratch_cell.extend_from_slice(&self.cell_start[..nc]);
        let mut order = std::mem::take(&mut self.order);
        order.clear();
        order.resize(cells.len(), 0);
        for (i, &c) in cells.iter().enumerate() {
            let slot = &mut self.scratch_cell[c as usize];
            order[*slot as usize] = i as u32;
            *slot += 1;
        }
        fn permute<T: Copy>(v: &mut Vec<T>, scratch: &mut Vec<T>, order: &[u32]) {
            scratch.clear();
            scratch.extend(order.iter().map(|&i| v[i as usize]));
            std::mem::swap(v, scratch);
        }
        let (vectors, scalars) = (&mut self.scratch_vectors, &mut self.scratch_scalars);
        permute(&mut self.x, vectors, &order);
        permute(&mut self.u, vectors, &order);
        permute(&mut self.u_old, vectors, &order);
        permute(&mut self.rho, scalars, &order);
        permute(&mut self.p, scalars, &order);
        permute(&mut self.rho_old, scalars, &order);
        permute(&mut self.wall, &mut self.scratch_flags, &order);
        self.order = order;
        self.cells = cells;
    }

    /// The fused pass: `du/dt` and `drho/dt` of every particle, each pair once (a cell with
    /// itself and four of its neighbours: right, and the three above), its terms added to
    /// both particles.
    fn rates(&mut self) {
        let (h, m) = (self.h, self.mass);
        let support2 = 4.0 * h * h;
        let grad = 35.0 / (4.0 * std::f64::consts::PI * h.powi(4));
        let eta2 = 0.01 * h * h;
        let (x, u, rho, p) = (&self.x, &self.u, &self.rho, &self.p);
        let (du, drho) = (&mut self.du, &mut self.drho);
        du.iter_mut().for_each(|a| *a = [0.0, -G]);
        drho.iter_mut().for_each(|d| *d = 0.0);
        let [nx, ny] = self.grid.n_cells;
        let starts = &self.cell_start;
        let range = |cx: usize, cy: usize| {
            let c = cy * nx + cx;
            starts[c] as usize..starts[c + 1] as usize
        };
        for cy in 0..ny {
            for cx in 0..nx {
                let own = range(cx, cy);
                let mut others = [own.clone(), 0..0, 0..0, 0..0, 0..0];
                if cx + 1 < nx {
                    others[1] = range(cx + 1, cy);
                }
                if cy + 1 < ny {
                    if cx > 0 {
                        others[2] = range(cx - 1, cy + 1);
                    }
                    others[3] = range(cx, cy + 1);
                    if cx + 1 < nx {
                        others[4] = range(cx + 1, cy + 1);
                    }
                }
                for i in own.clone() {
                    let (xi, ui, ri) = (x[i], u[i], rho[i]);
                    let pr_i = p[i] / (ri * ri);
                    let (mut ax, mut ay, mut dr) = (0.0, 0.0, 0.0);
                    for (k, js) in others.iter().enumerate() {
                        // In its own cell, each pair once: the particles after `i`.
                        let from = if k == 0 { i + 1 } else { js.start };
                        for j in from..js.end {
                            let (rx, ry) = (xi[0] - x[j][0], xi[1] - x[j][1]);
                            let r2 = rx * rx + ry * ry;
                            if r2 >= support2 {
                                continue;
                            }
                            let q = r2.sqrt() / h;
                            let s = 1.0 - 0.5 * q;
                            let f = -grad * s * s * s; // grad_i W = f x_ij = -grad_j W
                            let (vx, vy) = (ui[0] - u[j][0], ui[1] - u[j][1]);
                            let vr = vx * rx + vy * ry;
                            let mut coef = pr_i + p[j] / (rho[j] * rho[j]);
                            if vr < 0.0 {
                                let mu = h * vr / (r2 + eta2);
                                coef -= ALPHA * C0 * mu / (0.5 * (ri + rho[j]));
                            }
                            let (fx, fy) = (m * coef * f * rx, m * coef * f * ry);
                            dr += m * f * vr;
                            drho[j] += m * f * vr;
                            ax -= fx;
                            ay -= fy;
                            du[j][0] += fx;
                            du[j][1] += fy;
                        }
                    }
                    drho[i] += dr;
                    du[i][0] += ax;
                    du[i][1] += ay;
                }
            }
        }
        for (a, &w) in du.iter_mut().zip(&self.wall) {
            if w {
                *a = [0.0, 0.0];
            }
        }
    }

    /// One step: sort, the fused pass, the Verlet scheme.
    pub fn step(&mut self) {
        self.sort();
        self.rates();
        let dt = self.dt;
        // u^{n+1} = u^{n-1} + 2 dt a^n (an Euler step u^n + dt a^n every EULER_EVERY steps),
        // x^{n+1} = x^n + dt u^n + dt^2/2 a^n; the density as the velocity.
        #[allow(clippy::manual_is_multiple_of)] // `is_multiple_of` is newer than the MSRV
        let lag = self.steps % EULER_EVERY != 0;
        let span = if lag { 2.0 * dt } else { dt };
        for k in 0..self.x.len() {
            let rho_base = if lag { self.rho_old[k] } else { self.rho[k] };
            let rho_new = rho_base + span * self.drho[k];
            self.rho_old[k] = self.rho[k];
            self.rho[k] = if self.wall[k] {
                rho_new.max(RHO0)
            } else {
                rho_new
            };
            self.p[k] = tait(self.rho[k]);
            if !self.wall[k] {
                let (u, a) = (self.u[k], self.du[k]);
                let base = if lag { self.u_old[k] } else { u };
                self.x[k][0] += dt * u[0] + 0.5 * dt * dt * a[0];
                self.x[k][1] += dt * u[1] + 0.5 * dt * dt * a[1];
                self.u_old[k] = u;
                self.u[k] = [base[0] + span * a[0], base[1] + span * a[1]];
            }
        }
        self.time += dt;
        self.steps += 1;
    }
}
