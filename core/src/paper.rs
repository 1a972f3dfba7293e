//! The paper's published results, as data for tests, demos and tuning reports.
//!
//! Both tables step the setpoint from 0 to 100 mm and run 20 s; the %OS column is 0 in
//! every row of both and is not repeated here. Table 1 prints Sse as "=0" (approximately
//! zero) for alpha < 1.

/// One observer's published figures for one alpha.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Published {
    /// Steady-state error, mm (0 where the paper prints "=0").
    pub sse_mm: f64,
    /// Rise time 10-90 %, s.
    pub rise_time: f64,
    /// 2 % settling time, s.
    pub settling_time: f64,
}

/// One row of a table: alpha and both observers' figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// Reference-trajectory pole.
    pub alpha: f64,
    /// PFC with the reduced-order observer.
    pub reduced: Published,
    /// PFC with the full-order observer.
    pub full: Published,
}

const fn row(alpha: f64, reduced: (f64, f64, f64), full: (f64, f64, f64)) -> Row {
    Row {
        alpha,
        reduced: Published {
            sse_mm: reduced.0,
            rise_time: reduced.1,
            settling_time: reduced.2,
        },
        full: Published {
            sse_mm: full.0,
            rise_time: full.1,
            settling_time: full.2,
        },
    }
}

/// Table 1, simulation (alpha 0.90 .. 0.99; at alpha = 1.00 nothing moves, Sse = 100 mm).
pub const TABLE1: [Row; 6] = [
    row(0.90, (0.0, 0.5665, 0.8166), (0.0, 0.5665, 0.8163)),
    row(0.95, (0.0, 0.6379, 1.0493), (0.0, 0.6379, 1.0485)),
    row(0.96, (0.0, 0.6953, 1.1874), (0.0, 0.6949, 1.1863)),
    row(0.97, (0.0, 0.8130, 1.4394), (0.0, 0.8122, 1.4378)),
    row(0.98, (0.0, 1.1080, 2.0030), (0.0, 1.1066, 2.0004)),
    row(0.99, (0.0, 2.1909, 3.9114), (0.0, 2.1878, 3.9058)),
];

/// Table 2, real-time experiment on the actuator (alpha 0.90 .. 0.99).
pub const TABLE2: [Row; 6] = [
    row(0.90, (0.45, 0.6568, 0.9455), (0.56, 0.6610, 0.9440)),
    row(0.95, (1.23, 0.7235, 1.1155), (1.89, 0.7073, 1.0840)),
    row(0.96, (1.48, 0.7639, 1.2643), (2.05, 0.7510, 1.1269)),
    row(0.97, (1.87, 0.8771, 1.4399), (3.09, 0.8086, 1.2887)),
    row(0.98, (3.30, 1.1727, 1.8131), (4.92, 1.0798, 1.6384)),
    row(0.99, (6.48, 2.2718, 3.2189), (9.30, 1.7986, 2.5966)),
];
