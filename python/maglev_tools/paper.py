"""The numbers Yau's paper states (../shared/paper/), in SI, for placing beside the FMU's."""

G = 9.81

TABLE1 = {  # properties and natural frequencies of the suspended beam
    "L (m)": 80.0,
    "EI (N m^2)": 2.96e10,
    "EcAc (N)": 1.6e10,
    "m (kg/m)": 5000.0,
    "c (N s/m^2)": 1880.0,
    "y0 (m)": 8.8,
    "EcAc/Le (kN/m)": 1.82e5,
    "f1 (Hz)": 2.42,
    "f2 (Hz)": 2.72,
}
MODE_TYPES = {1: "antisymmetric", 2: "symmetric"}  # section 6: first antisymmetric below first symmetric

TABLE2 = {
    "d (m)": 25.0, "d1 (m)": 20.0, "d2 (m)": 5.0, "Mv (t)": 18.0, "mw (t)": 2.0, "i0 (A)": 25.0, "R0 (ohm)": 1.0,
    "v_res1 (km/h)": 218.0, "v_res2 (km/h)": 245.0,
}

TABLE3 = {"K_cr": 1.2, "T_cr (s)": 0.31, "Kp": 0.72, "Ki": 4.65, "Kd": 0.047}
LQR_TARGET = {"natural frequency (rad/s)": 2.3, "damping ratio": 0.87}

TR06 = {"L (m)": 24.854, "EI (N m^2)": 2.456e10, "m (kg/m)": 3760.0, "M (kg)": 7600.0, "h0 (m)": 0.008,
        "i0 (A)": 37.0, "R0 (ohm)": 1.1, "Kp": 0.015, "Ki": 20.0, "Kd": 0.027, "d1 (m)": 3.0, "d2 (m)": 3.0,
        "v (km/h)": 400.0}

SECTION_6_3 = {"a_v,max peaks at (km/h)": 218.0, "a_v,max suppressed at (km/h)": 245.0}
SECTION_6_4 = {"beam a_b,max with seismic inputs (m/s^2)": 0.5 * G, "coded acceleration limit (m/s^2)": 0.05 * G,
               "wave speed (m/s)": 1000.0, "lag L/c (s)": 0.08, "entry time (s)": 25.0,
               "strong shaking (s)": (25.0, 28.0)}
SECTION_6_5 = {"a_max (m/s^2)": 0.5, "dh (m)": 0.02, "wave speeds (m/s)": (1000.0, 500.0)}
