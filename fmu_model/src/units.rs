//! Units: SI base-unit exponents plus a fixed table of the units models use.

/// A unit as written to `<UnitDefinitions>`: `value_SI = factor * value`, dimension given by
/// the exponents of the SI base units (and `rad`).
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDefinition {
    /// Unit name as used in the `unit=` attribute, e.g. `"N.s/m"`.
    pub name: &'static str,
    /// Exponent of kilogram.
    pub kg: i8,
    /// Exponent of metre.
    pub m: i8,
    /// Exponent of second.
    pub s: i8,
    /// Exponent of ampere.
    pub A: i8,
    /// Exponent of kelvin.
    pub K: i8,
    /// Exponent of mole.
    pub mol: i8,
    /// Exponent of candela.
    pub cd: i8,
    /// Exponent of radian.
    pub rad: i8,
    /// Scale to the SI unit of the same dimension (1 for coherent SI units).
    pub factor: f64,
}

impl UnitDefinition {
    /// A coherent SI unit from exponents in the order kg, m, s, A, K, mol, cd, rad.
    pub const fn si(name: &'static str, e: [i8; 8]) -> Self {
        Self {
            name,
            kg: e[0],
            m: e[1],
            s: e[2],
            A: e[3],
            K: e[4],
            mol: e[5],
            cd: e[6],
            rad: e[7],
            factor: 1.0,
        }
    }

    /// The same dimension with a scale factor to SI (e.g. `mm` = `m` scaled by 1e-3).
    pub const fn scaled(self, name: &'static str, factor: f64) -> Self {
        Self { name, factor, ..self }
    }

    /// Exponents in the order kg, m, s, A, K, mol, cd, rad.
    pub const fn exponents(&self) -> [i8; 8] {
        [self.kg, self.m, self.s, self.A, self.K, self.mol, self.cd, self.rad]
    }
}

/// Fixed table of SI units (coherent, factor 1) that the models in this project use.
pub mod si {
    use super::UnitDefinition as U;

    //                                        kg  m   s   A   K mol cd rad
    /// Dimensionless, `"1"`.
    pub const ONE: U = U::si("1", [0, 0, 0, 0, 0, 0, 0, 0]);
    /// Metre.
    pub const M: U = U::si("m", [0, 1, 0, 0, 0, 0, 0, 0]);
    /// Square metre.
    pub const M2: U = U::si("m2", [0, 2, 0, 0, 0, 0, 0, 0]);
    /// Metre per second.
    pub const M_PER_S: U = U::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]);
    /// Metre per second squared.
    pub const M_PER_S2: U = U::si("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]);
    /// Metre per second cubed (jerk).
    pub const M_PER_S3: U = U::si("m/s3", [0, 1, -3, 0, 0, 0, 0, 0]);
    /// Kilogram.
    pub const KG: U = U::si("kg", [1, 0, 0, 0, 0, 0, 0, 0]);
    /// Kilogram per metre (mass per length).
    pub const KG_PER_M: U = U::si("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]);
    /// Kilogram square metre (moment of inertia).
    pub const KG_M2: U = U::si("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]);
    /// Second.
    pub const S: U = U::si("s", [0, 0, 1, 0, 0, 0, 0, 0]);
    /// Hertz.
    pub const HZ: U = U::si("Hz", [0, 0, -1, 0, 0, 0, 0, 0]);
    /// Newton.
    pub const N: U = U::si("N", [1, 1, -2, 0, 0, 0, 0, 0]);
    /// Newton per metre (stiffness).
    pub const N_PER_M: U = U::si("N/m", [1, 0, -2, 0, 0, 0, 0, 0]);
    /// Newton second per metre (damping).
    pub const N_S_PER_M: U = U::si("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]);
    /// Newton per square metre (stress; same dimension as `PA`).
    pub const N_PER_M2: U = U::si("N/m2", [1, -1, -2, 0, 0, 0, 0, 0]);
    /// Pascal.
    pub const PA: U = U::si("Pa", [1, -1, -2, 0, 0, 0, 0, 0]);
    /// Newton second per square metre (distributed damping, dynamic viscosity).
    pub const N_S_PER_M2: U = U::si("N.s/m2", [1, -1, -1, 0, 0, 0, 0, 0]);
    /// Newton square metre (bending stiffness EI).
    pub const N_M2: U = U::si("N.m2", [1, 3, -2, 0, 0, 0, 0, 0]);
    /// Newton metre (torque, moment).
    pub const N_M: U = U::si("N.m", [1, 2, -2, 0, 0, 0, 0, 0]);
    /// Metre per newton (compliance).
    pub const M_PER_N: U = U::si("m/N", [-1, 0, 2, 0, 0, 0, 0, 0]);
    /// Joule.
    pub const J: U = U::si("J", [1, 2, -2, 0, 0, 0, 0, 0]);
    /// Watt.
    pub const W: U = U::si("W", [1, 2, -3, 0, 0, 0, 0, 0]);
    /// Ampere.
    pub const A: U = U::si("A", [0, 0, 0, 1, 0, 0, 0, 0]);
    /// Ampere per metre (current per position error).
    pub const A_PER_M: U = U::si("A/m", [0, -1, 0, 1, 0, 0, 0, 0]);
    /// Volt.
    pub const V: U = U::si("V", [1, 2, -3, -1, 0, 0, 0, 0]);
    /// Volt per metre.
    pub const V_PER_M: U = U::si("V/m", [1, 1, -3, -1, 0, 0, 0, 0]);
    /// Ohm.
    pub const OHM: U = U::si("Ohm", [1, 2, -3, -2, 0, 0, 0, 0]);
    /// Henry.
    pub const H: U = U::si("H", [1, 2, -2, -2, 0, 0, 0, 0]);
    /// Newton per ampere (force constant).
    pub const N_PER_A: U = U::si("N/A", [1, 1, -2, -1, 0, 0, 0, 0]);
    /// Newton per ampere squared (magnetic force coefficient).
    pub const N_PER_A2: U = U::si("N/A2", [1, 1, -2, -2, 0, 0, 0, 0]);
    /// Newton square metre per ampere squared (gap-dependent magnet force coefficient).
    pub const N_M2_PER_A2: U = U::si("N.m2/A2", [1, 3, -2, -2, 0, 0, 0, 0]);
    /// Volt metre per ampere (proportional gain: position error scaled by a current).
    pub const V_M_PER_A: U = U::si("V.m/A", [1, 3, -3, -2, 0, 0, 0, 0]);
    /// Volt metre per ampere second (integral gain).
    pub const V_M_PER_A_S: U = U::si("V.m/(A.s)", [1, 3, -4, -2, 0, 0, 0, 0]);
    /// Volt second metre per ampere (derivative gain).
    pub const V_S_M_PER_A: U = U::si("V.s.m/A", [1, 3, -2, -2, 0, 0, 0, 0]);
    /// Radian.
    pub const RAD: U = U::si("rad", [0, 0, 0, 0, 0, 0, 0, 1]);
    /// Radian per second.
    pub const RAD_PER_S: U = U::si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]);
    /// Radian per metre (wavenumber, curvature).
    pub const RAD_PER_M: U = U::si("rad/m", [0, -1, 0, 0, 0, 0, 0, 1]);
    /// Square metre radian per metre (slope-area, e.g. mode-shape integrals).
    pub const M2_RAD_PER_M: U = U::si("m2.rad/m", [0, 1, 0, 0, 0, 0, 0, 1]);
    /// Kelvin.
    pub const K: U = U::si("K", [0, 0, 0, 0, 1, 0, 0, 0]);

    /// Every unit of this table, for look-up by name.
    pub const ALL: &[U] = &[
        ONE,
        M,
        M2,
        M_PER_S,
        M_PER_S2,
        M_PER_S3,
        KG,
        KG_PER_M,
        KG_M2,
        S,
        HZ,
        N,
        N_PER_M,
        N_S_PER_M,
        N_PER_M2,
        PA,
        N_S_PER_M2,
        N_M2,
        N_M,
        M_PER_N,
        J,
        W,
        A,
        A_PER_M,
        V,
        V_PER_M,
        OHM,
        H,
        N_PER_A,
        N_PER_A2,
        N_M2_PER_A2,
        V_M_PER_A,
        V_M_PER_A_S,
        V_S_M_PER_A,
        RAD,
        RAD_PER_S,
        RAD_PER_M,
        M2_RAD_PER_M,
        K,
    ];

    /// Looks a unit of this table up by its name.
    pub fn by_name(name: &str) -> Option<U> {
        ALL.iter().copied().find(|u| u.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::si;

    #[test]
    fn table_names_are_unique_and_dimensions_are_consistent() {
        for (i, a) in si::ALL.iter().enumerate() {
            for b in &si::ALL[i + 1..] {
                assert_ne!(a.name, b.name, "duplicate unit name");
            }
        }
        // Derived units agree with products of their parts.
        let add = |a: [i8; 8], b: [i8; 8]| -> [i8; 8] { std::array::from_fn(|i| a[i] + b[i]) };
        let neg = |a: [i8; 8]| -> [i8; 8] { a.map(|x| -x) };
        let e = |u: super::UnitDefinition| u.exponents();
        assert_eq!(e(si::N), add(e(si::KG), e(si::M_PER_S2)));
        assert_eq!(e(si::PA), e(si::N_PER_M2));
        assert_eq!(e(si::OHM), add(e(si::V), neg(e(si::A))));
        assert_eq!(e(si::V_M_PER_A), add(e(si::OHM), e(si::M)));
        assert_eq!(e(si::V_M_PER_A_S), add(e(si::V_M_PER_A), e(si::HZ)));
        assert_eq!(e(si::V_S_M_PER_A), add(e(si::V_M_PER_A), e(si::S)));
        assert_eq!(e(si::N_M2), add(e(si::N), e(si::M2)));
        assert_eq!(e(si::M_PER_N), neg(e(si::N_PER_M)));
        assert_eq!(si::by_name("N.s/m"), Some(si::N_S_PER_M));
        assert_eq!(si::by_name("furlong"), None);
    }
}
