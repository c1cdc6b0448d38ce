"""The Python module against identities of the dynamics and the library's documented errors.

Run by CTest (python_bindings) with PYTHONPATH at the build tree's python/ folder.
"""
import os
import pathlib
import tempfile
import unittest

import numpy as np

import ardl

MODELS = pathlib.Path(os.environ.get("ARDL_MODEL_DIR", pathlib.Path(__file__).resolve().parents[2] / "models"))
TWO_LINK = pathlib.Path(__file__).resolve().parents[1] / "data" / "two_link.urdf"


def lwr():
    return ardl.load_urdf(str(MODELS / "kuka_lwr4.urdf"))


def random_state(model, rng):
    lo = np.where(np.isfinite(model.lower_position_limits()), model.lower_position_limits(), -np.pi)
    hi = np.where(np.isfinite(model.upper_position_limits()), model.upper_position_limits(), np.pi)
    return lo + (hi - lo) * rng.random(model.nq), rng.uniform(-1, 1, model.nv), rng.uniform(-1, 1, model.nv)


class Dynamics(unittest.TestCase):
    def setUp(self):
        self.model = lwr()
        self.ws = ardl.Workspace(self.model)
        self.rng = np.random.default_rng(1)

    def test_model_properties(self):
        m = self.model
        self.assertEqual((m.nq, m.nv, m.num_parameters), (7, 7, 70))
        self.assertEqual(m.joint_names()[0], "lwr_joint_1")
        self.assertEqual(m.parameter_names()[:2], ["lwr_link_1.m", "lwr_link_1.mcx"])
        self.assertEqual(m.parameters.shape, (70,))
        self.assertEqual(m.joint_index("lwr_joint_3"), 2)
        self.assertEqual(m.diagnostics, [])
        self.assertIn("kuka_lwr4", repr(m))

    def test_inverse_dynamics_is_m_qdd_plus_c_qd_plus_g(self):
        q, qd, qdd = random_state(self.model, self.rng)
        tau = ardl.inverse_dynamics(self.model, self.ws, q, qd, qdd)
        M = ardl.mass_matrix(self.model, self.ws, q)
        C = ardl.coriolis_matrix(self.model, self.ws, q, qd)
        g = ardl.gravity_torques(self.model, self.ws, q)
        np.testing.assert_allclose(M, M.T, atol=1e-14)
        self.assertTrue(np.all(np.linalg.eigvalsh(M) > 0))
        np.testing.assert_allclose(M @ qdd + C @ qd + g, tau, atol=1e-12)
        np.testing.assert_allclose(ardl.coriolis_times_velocity(self.model, self.ws, q, qd), C @ qd, atol=1e-12)

    def test_floating_base(self):
        m = ardl.load_urdf(str(MODELS / "kuka_lwr4.urdf"), root_joint="floating")
        self.assertEqual((m.nq, m.nv, m.has_multi_dof_joints), (14, 13, True))
        names = ardl.velocity_coordinate_names(m)
        self.assertEqual((len(names), names[0], names[5], names[6]), (13, "root_joint_wx", "root_joint_vz", "lwr_joint_1"))
        ws = ardl.Workspace(m)
        q = ardl.neutral_configuration(m)
        np.testing.assert_array_equal(q[3:7], [0, 0, 0, 1])  # quaternion (x, y, z, w)
        qd, qdd = self.rng.uniform(-1, 1, m.nv), self.rng.uniform(-1, 1, m.nv)
        q = ardl.integrate(m, q, qd, 0.3)
        np.testing.assert_allclose(ardl.difference(m, ardl.neutral_configuration(m), q), 0.3 * qd, atol=1e-12)
        tau = ardl.inverse_dynamics(m, ws, q, qd, qdd)
        np.testing.assert_allclose(ardl.forward_dynamics(m, ws, q, qd, tau), qdd, atol=1e-10)
        # The derivatives along the tangent directions of integrate(): central differences.
        dq, dqd = ardl.inverse_dynamics_derivatives(m, ws, q, qd, qdd)
        self.assertEqual(dq.shape, (m.nv, m.nv))
        h = 1e-6
        for k in (0, 3, 5, 6, 12):  # the root's rotation and position, the joints
            e = h * np.eye(m.nv)[k]
            fd = (ardl.inverse_dynamics(m, ws, ardl.integrate(m, q, e, 1.0), qd, qdd)
                  - ardl.inverse_dynamics(m, ws, ardl.integrate(m, q, -e, 1.0), qd, qdd)) / (2 * h)
            np.testing.assert_allclose(dq[:, k], fd, atol=1e-6)
            fd = (ardl.inverse_dynamics(m, ws, q, qd + e, qdd) - ardl.inverse_dynamics(m, ws, q, qd - e, qdd)) / (2 * h)
            np.testing.assert_allclose(dqd[:, k], fd, atol=1e-6)
        q[3:7] *= 1.01
        with self.assertRaises(ardl.InvalidArgumentError):
            ardl.mass_matrix(m, ws, q)
        with self.assertRaises(ardl.InvalidArgumentError):
            ardl.load_urdf(str(MODELS / "kuka_lwr4.urdf"), root_joint="planar")
        if hasattr(ardl, "FourierTrajectory"):
            # The experiment's reference on the floating LWR: q_d of size nq with a unit quaternion,
            # qd_d the body velocity of the motion (central differences through difference()).
            options = ardl.FourierTrajectoryOptions()
            options.max_amplitude = 0.3
            reference = ardl.FourierTrajectory(m, options)
            q_d, qd_d, qdd_d = reference.evaluate(1.3)
            self.assertEqual((q_d.shape, qd_d.shape, qdd_d.shape), ((m.nq,), (m.nv,), (m.nv,)))
            self.assertAlmostEqual(np.linalg.norm(q_d[3:7]), 1.0, delta=1e-15)
            h = 1e-5
            rate = ardl.difference(m, reference.evaluate(1.3 - h)[0], reference.evaluate(1.3 + h)[0]) / (2 * h)
            np.testing.assert_allclose(rate, qd_d, atol=1e-8)

    def test_forward_dynamics_inverts_inverse_dynamics(self):
        q, qd, qdd = random_state(self.model, self.rng)
        tau = ardl.inverse_dynamics(self.model, self.ws, q, qd, qdd)
        np.testing.assert_allclose(ardl.forward_dynamics(self.model, self.ws, q, qd, tau), qdd, atol=1e-10)

    def test_mdot_is_c_plus_c_transpose(self):
        q, qd, _ = random_state(self.model, self.rng)
        h = 1e-6
        Mdot = (ardl.mass_matrix(self.model, self.ws, q + h * qd) - ardl.mass_matrix(self.model, self.ws, q - h * qd)) / (2 * h)
        C = ardl.coriolis_matrix(self.model, self.ws, q, qd)
        np.testing.assert_allclose(C + C.T, Mdot, atol=1e-7)

    def test_energies_and_parameters_argument(self):
        q, qd, _ = random_state(self.model, self.rng)
        M = ardl.mass_matrix(self.model, self.ws, q)
        self.assertAlmostEqual(ardl.kinetic_energy(self.model, self.ws, q, qd), 0.5 * qd @ M @ qd, places=12)
        theta = 2.0 * self.model.parameters
        np.testing.assert_allclose(ardl.mass_matrix(self.model, self.ws, q, theta), 2.0 * M, atol=1e-13)

    def test_jacobian_gives_the_frame_velocity_by_finite_differences(self):
        q, qd, _ = random_state(self.model, self.rng)
        frame = self.model.frame_index("lwr_link_7")
        J = ardl.frame_jacobian(self.model, self.ws, q, frame, ardl.ReferenceFrame.LocalWorldAligned)
        self.assertEqual(J.shape, (6, 7))
        h = 1e-6
        _, p_plus = ardl.frame_pose(self.model, self.ws, q + h * qd, frame)
        _, p_minus = ardl.frame_pose(self.model, self.ws, q - h * qd, frame)
        np.testing.assert_allclose(J[3:] @ qd, (p_plus - p_minus) / (2 * h), atol=1e-8)

    def test_results_are_new_arrays(self):
        q, qd, qdd = random_state(self.model, self.rng)
        tau = ardl.inverse_dynamics(self.model, self.ws, q, qd, qdd)
        kept = tau.copy()
        ardl.inverse_dynamics(self.model, self.ws, q, 2 * qd, qdd)
        np.testing.assert_array_equal(tau, kept)

    def test_lists_and_integer_arrays_are_accepted(self):
        tau = ardl.gravity_torques(self.model, self.ws, [0, 0, 0, 0, 0, 0, 0])
        np.testing.assert_allclose(tau, ardl.gravity_torques(self.model, self.ws, np.zeros(7)))


class Regressors(unittest.TestCase):
    def test_regressor_times_parameters_is_inverse_dynamics(self):
        model = lwr()
        layout = ardl.ParameterLayout.with_joint_parameters(model, viscous=True, coulomb=True)
        self.assertEqual(layout.size, 70 + 14)
        self.assertEqual(layout.names[70], "lwr_joint_1.Fv")
        ws = ardl.Workspace(model, layout)
        rng = np.random.default_rng(2)
        q, qd, qdd = random_state(model, rng)
        Y = ardl.inverse_dynamics_regressor(model, ws, layout, q, qd, qdd)
        theta = layout.parameters(model)
        theta[70:] = 0.0  # no friction: the rigid-body torque
        np.testing.assert_allclose(Y @ theta, ardl.inverse_dynamics(model, ws, q, qd, qdd), atol=1e-12)
        # Slotine-Li products equal the products with the formed matrix.
        qd_r, qdd_r, s = rng.uniform(-1, 1, (3, 7))
        Y_sl = ardl.slotine_li_regressor(model, ws, layout, q, qd, qd_r, qdd_r)
        np.testing.assert_allclose(ardl.slotine_li_regressor_times(model, ws, layout, q, qd, qd_r, qdd_r, theta),
                                   Y_sl @ theta, atol=1e-12)
        np.testing.assert_allclose(ardl.slotine_li_regressor_transpose_times(model, ws, layout, q, qd, qd_r, qdd_r, s),
                                   Y_sl.T @ s, atol=1e-12)

    def test_base_parameters_keep_the_torque(self):
        model = lwr()
        layout = ardl.ParameterLayout.inertial(model)
        base = ardl.compute_base_parameters(model, layout)
        self.assertEqual((base.size, base.full_size), (43, 70))
        self.assertEqual(len(base.names), 43)
        ws = ardl.Workspace(model, layout)
        rng = np.random.default_rng(3)
        theta = layout.parameters(model)
        for _ in range(3):
            q, qd, qdd = random_state(model, rng)
            Y = ardl.inverse_dynamics_regressor(model, ws, layout, q, qd, qdd)
            np.testing.assert_allclose(base.reduce(Y) @ base.project(theta), Y @ theta, atol=1e-10)
        theta_b = base.project(theta)
        full = base.full_parameters(theta_b, np.zeros(70))
        np.testing.assert_allclose(base.project(full), theta_b, atol=1e-12)
        self.assertEqual(base.regrouping_matrix.shape, (43, 70))


    def test_more_kinematics_and_dynamics(self):
        model = lwr()
        ws = ardl.Workspace(model)
        rng = np.random.default_rng(5)
        q, qd, qdd = random_state(model, rng)
        C = ardl.coriolis_matrix(model, ws, q, qd)
        np.testing.assert_allclose(ardl.coriolis_transpose_times_velocity(model, ws, q, qd), C.T @ qd, atol=1e-12)
        np.testing.assert_allclose(ardl.slotine_li_torques(model, ws, q, qd, qd, qdd),
                                   ardl.inverse_dynamics(model, ws, q, qd, qdd), atol=1e-12)
        poses = ardl.forward_kinematics(model, ws, q)
        self.assertEqual(len(poses), 7)
        R, p = ardl.frame_pose(model, ws, q, model.frame_index("lwr_link_7"))
        np.testing.assert_allclose(poses[6][0], R, atol=1e-14)
        np.testing.assert_allclose(poses[6][1], p, atol=1e-14)
        frame = model.frame_index("lwr_link_7")
        v = ardl.frame_velocity(model, ws, q, qd, frame)
        np.testing.assert_allclose(v, ardl.frame_jacobian(model, ws, q, frame) @ qd, atol=1e-12)
        velocities = ardl.body_velocities(model, ws, q, qd)
        self.assertEqual(velocities.shape, (7, 6))
        np.testing.assert_allclose(velocities[6], v, atol=1e-12)

    def test_standard_regressor_products_and_the_fused_slotine_li_step(self):
        model = lwr()
        layout = ardl.ParameterLayout.with_joint_parameters(model, viscous=True, coulomb=True)
        ws = ardl.Workspace(model, layout)
        rng = np.random.default_rng(6)
        q, qd, qdd = random_state(model, rng)
        theta, s = rng.uniform(-1, 1, layout.size), rng.uniform(-1, 1, 7)
        Y = ardl.inverse_dynamics_regressor(model, ws, layout, q, qd, qdd)
        np.testing.assert_allclose(ardl.inverse_dynamics_regressor_times(model, ws, layout, q, qd, qdd, theta),
                                   Y @ theta, atol=1e-12)
        np.testing.assert_allclose(ardl.inverse_dynamics_regressor_transpose_times(model, ws, layout, q, qd, qdd, s),
                                   Y.T @ s, atol=1e-12)
        qd_r, qdd_r = rng.uniform(-1, 1, (2, 7))
        times, transpose_times = ardl.slotine_li_regressor_times_and_transpose_times(
            model, ws, layout, q, qd, qd_r, qdd_r, theta, s)
        Y_sl = ardl.slotine_li_regressor(model, ws, layout, q, qd, qd_r, qdd_r)
        np.testing.assert_allclose(times, Y_sl @ theta, atol=1e-12)
        np.testing.assert_allclose(transpose_times, Y_sl.T @ s, atol=1e-12)

    def test_base_parameter_structure(self):
        model = lwr()
        layout = ardl.ParameterLayout.inertial(model)
        base = ardl.compute_base_parameters(model, layout)
        ws = ardl.Workspace(model, layout)
        q, qd, qdd = random_state(model, np.random.default_rng(7))
        Y = ardl.inverse_dynamics_regressor(model, ws, layout, q, qd, qdd)
        kept, dependent = base.independent_columns, base.dependent_columns
        self.assertEqual(len(kept) + len(dependent), 70)
        np.testing.assert_allclose(Y[:, dependent], Y[:, kept] @ base.dependency_matrix, atol=1e-10)
        pivots = base.relative_pivots
        self.assertTrue(np.all(pivots[:43] > base.threshold))
        self.assertTrue(np.all(pivots[43:] <= base.threshold))

    def test_excitation_trajectory(self):
        model = lwr()
        layout = ardl.ParameterLayout.inertial(model)
        base = ardl.compute_base_parameters(model, layout)
        options = ardl.ExcitationOptions()
        options.iterations, options.condition_samples = 10, 40
        trajectory = ardl.optimize_excitation(model, layout, base, options)
        self.assertEqual(trajectory.a.shape, (7, options.harmonics))
        self.assertAlmostEqual(trajectory.period, 1.0 / options.base_frequency_hz)
        cond = ardl.excitation_condition_number(model, layout, base, trajectory, 40)
        self.assertTrue(np.isfinite(cond) and cond > 1.0)
        # qd and qdd are the derivatives of q.
        h, t = 1e-5, 1.3
        q1, _, _ = trajectory.evaluate(t - h)
        q2, qd, qdd = trajectory.evaluate(t)
        q3, qd3, _ = trajectory.evaluate(t + h)
        np.testing.assert_allclose((q3 - q1) / (2 * h), qd, atol=1e-7)
        np.testing.assert_allclose((qd3 - trajectory.evaluate(t - h)[1]) / (2 * h), qdd, atol=1e-6)
        within = model.lower_position_limits() <= q2
        self.assertTrue(np.all(within))

    def test_model_builder_pendulum_against_its_closed_form(self):
        mass, length, inertia = 2.0, 0.5, 0.01
        builder = ardl.ModelBuilder("pendulum")
        builder.add_massless_link("base")
        builder.add_link("arm", mass, [length, 0.0, 0.0], np.diag([inertia, inertia, inertia]))
        builder.add_joint("hinge", ardl.JointType.Revolute, "base", "arm", axis=[0.0, 1.0, 0.0],
                          lower=-2.0, upper=2.0, damping=0.1)
        model = builder.build()
        self.assertEqual((model.nv, model.joint_names()), (1, ["hinge"]))
        ws = ardl.Workspace(model)
        q = np.array([0.4])
        np.testing.assert_allclose(ardl.mass_matrix(model, ws, q), [[inertia + mass * length ** 2]], rtol=1e-14)
        # Turning about y, the centre of mass is at x = l cos q, z = -l sin q: V = -m g0 l sin q, g = dV/dq.
        np.testing.assert_allclose(ardl.gravity_torques(model, ws, q), [-mass * 9.81 * length * np.cos(0.4)],
                                   rtol=1e-13)
        with self.assertRaises(ardl.DimensionError):
            builder.add_link("bad", 1.0, [0.0, 0.0], np.eye(3))
        bad = ardl.ModelBuilder("bad")
        bad.add_massless_link("base")
        bad.add_joint("j", ardl.JointType.Revolute, "base", "missing")
        with self.assertRaises(ardl.ModelError):
            bad.build()

    def test_inertial_parameter_converters(self):
        R = np.linalg.qr(np.random.default_rng(8).normal(size=(3, 3)))[0]
        inertia_com = np.diag([0.02, 0.03, 0.04])
        pi = ardl.parameters_from_inertia(1.5, [0.1, -0.2, 0.3], inertia_com)
        self.assertEqual(ardl.inertial_parameter_suffixes()[4], "Ixx")
        mass, com, inertia = ardl.inertia_from_parameters(pi)
        self.assertAlmostEqual(mass, 1.5)
        np.testing.assert_allclose(com, [0.1, -0.2, 0.3], atol=1e-15)
        np.testing.assert_allclose(inertia, inertia_com, atol=1e-15)
        np.testing.assert_allclose(ardl.from_pseudo_inertia(ardl.pseudo_inertia(pi)), pi, atol=1e-15)
        np.testing.assert_allclose(ardl.from_urdf_order(ardl.to_urdf_order(pi)), pi, atol=0)
        self.assertTrue(ardl.is_physically_consistent(pi))
        rotated = ardl.parameters_from_inertia(1.5, [0.0, 0.0, 0.0], inertia_com, R)
        np.testing.assert_allclose(ardl.inertia_from_parameters(rotated)[2], R @ inertia_com @ R.T, atol=1e-15)
        bad = pi.copy()
        bad[4] = -1.0
        self.assertFalse(ardl.is_physically_consistent(bad))
        with self.assertRaises(ardl.DimensionError) as c:
            ardl.pseudo_inertia(pi[:9])
        self.assertIn("expected (10,)", str(c.exception))

class Identification(unittest.TestCase):
    def setUp(self):
        self.model = lwr()
        self.layout = ardl.ParameterLayout.inertial(self.model)
        self.base = ardl.compute_base_parameters(self.model, self.layout)
        self.theta = self.layout.parameters(self.model)
        ws = ardl.Workspace(self.model)
        rng = np.random.default_rng(4)
        states = [random_state(self.model, rng) for _ in range(200)]
        self.q, self.qd, self.qdd = (np.column_stack([s[k] for s in states]) for k in range(3))
        self.tau = np.column_stack([ardl.inverse_dynamics(self.model, ws, *s) for s in states])

    def test_least_squares_recovers_the_base_parameters(self):
        problem = ardl.stack_regressors(self.model, self.layout, self.q, self.qd, self.qdd, self.tau, self.base)
        self.assertEqual(problem.W.shape, (200 * 7, 43))
        result = ardl.least_squares(problem)
        truth = self.base.project(self.theta)
        np.testing.assert_allclose(result.estimate, truth, atol=1e-8 * np.abs(truth).max())
        self.assertLess(result.residual_rms, 1e-10)
        self.assertEqual(result.standard_deviation.shape, (43,))

    def test_physically_consistent_identification_keeps_pseudo_inertias_positive(self):
        noisy = self.tau + 0.01 * np.random.default_rng(5).standard_normal(self.tau.shape)
        problem = ardl.stack_regressors(self.model, self.layout, self.q, self.qd, self.qdd, noisy)
        options = ardl.PhysicalIdentificationOptions()
        options.prior = self.theta
        result = ardl.identify_physically_consistent(self.model, self.layout, problem, options)
        self.assertEqual(result.theta.shape, (70,))
        self.assertTrue(np.all(result.min_pseudo_inertia_eigenvalue > 0))
        self.assertLess(result.residual_rms, 0.011)  # the noise level: 0.01 N m
        self.assertGreater(result.newton_iterations, 0)

    def test_transposed_data_is_a_dimension_error(self):
        with self.assertRaises(ardl.DimensionError):
            ardl.stack_regressors(self.model, self.layout, self.q.T, self.qd.T, self.qdd.T, self.tau.T)

    def test_filtered_regressor_predicts_the_filtered_torque(self):
        reference = ardl.FourierTrajectory(self.model) if hasattr(ardl, "FourierTrajectory") else None
        if reference is None:
            self.skipTest("built without ardl::sim")
        dt, ws = 1e-3, ardl.Workspace(self.model)
        filtered = ardl.FilteredRegressor(self.model, self.layout, self.base, 5.0, dt)
        truth = self.base.project(self.theta)
        gap, scale = 0.0, 0.0
        for k in range(2000):
            q, qd, qdd = reference.evaluate(k * dt)
            W = filtered.update(q, qd)
            tau_f = filtered.filter_torque(ardl.inverse_dynamics(self.model, ws, q, qd, qdd))
            if k > 500:
                gap, scale = max(gap, np.abs(W @ truth - tau_f).max()), max(scale, np.abs(tau_f).max())
        self.assertLess(gap / scale, 1e-2)  # O(dt): the backward-difference torque


@unittest.skipUnless(hasattr(ardl, "Simulation"), "built without ardl::sim")
class Control(unittest.TestCase):
    """Direct adaptive control of the LWR IV in MuJoCo (no friction), from Python."""

    def setUp(self):
        self.model = lwr()
        self.layout = ardl.ParameterLayout.inertial(self.model)
        self.base = ardl.compute_base_parameters(self.model, self.layout)
        options = ardl.SimulationOptions()
        options.joint_damping = options.joint_friction = False
        self.sim = ardl.Simulation(self.model, str(MODELS / "kuka_lwr4.xml"), options)
        self.reference = ardl.FourierTrajectory(self.model)
        samples = [self.reference.evaluate(t) for t in np.linspace(0, 10, 100, endpoint=False)]
        self.q_s, self.qd_s, self.qdd_s = (np.column_stack([x[k] for x in samples]) for k in range(3))
        self.gains = ardl.TrackingGains.uniform(self.model.nv, 10.0, 1.0)
        self.gains.kd = ardl.inertia_scaled_feedback_gains(self.model, self.q_s, 20.0, self.sim.period)

    def test_no_collision_detection_where_nothing_can_collide(self):
        self.assertFalse(self.sim.detects_contacts)  # the LWR IV's geoms have contype = 0

    def test_direct_adaptation_lowers_the_feedback_torque(self):
        options = ardl.DirectAdaptiveOptions()
        options.dt = self.sim.period
        options.gamma_diagonal = ardl.mass_normalized_adaptation_gains(
            self.model, self.layout, self.base, self.q_s, self.qd_s, self.qdd_s, 1.0)
        controller = ardl.DirectAdaptiveController(self.model, self.layout, self.base, self.gains, options)
        self.assertEqual(controller.name, "direct_adaptive")
        self.assertEqual(controller.parameter_names, self.base.names)
        q_d, qd_d, _ = self.reference.evaluate(0.0)
        self.sim.reset(q_d, qd_d)
        feedback = []
        for k in range(4000):
            t = k * self.sim.period
            q_d, qd_d, qdd_d = self.reference.evaluate(t)
            tau = controller.compute(t, self.sim.q, self.sim.qd, q_d, qd_d, qdd_d)
            controller.learn(self.sim.tau if k else tau)
            self.sim.step(tau)
            feedback.append(np.linalg.norm(controller.feedback))
        first, last = np.sqrt(np.mean(np.square(feedback[:1000]))), np.sqrt(np.mean(np.square(feedback[-1000:])))
        self.assertLess(last, 0.5 * first)
        self.assertTrue(np.any(controller.parameters != 0.0))

    def test_non_finite_measurements_raise_and_change_nothing(self):
        controller = ardl.CompositeAdaptiveController(self.model, self.layout, self.base, self.gains)
        zero = np.zeros(7)
        controller.compute(0.0, zero, zero, zero, zero, zero)
        before = controller.parameters
        with self.assertRaises(ardl.NonFiniteError):
            controller.learn(np.full(7, np.nan))
        np.testing.assert_array_equal(controller.parameters, before)
        controller.learn(zero)
        with self.assertRaises(ardl.InvalidArgumentError):
            controller.learn(zero)  # a learn() needs a compute() before it

    def test_a_free_flying_body_is_held_by_its_wrench(self):
        # A free body with a ball-jointed arm in zero gravity: q has nq entries (quaternions
        # x, y, z, w), velocities and torques nv; feedback holds the base where it started.
        xml = """<mujoco><option gravity="0 0 0" timestep="0.001"/><worldbody>
          <body name="base" pos="0 0 1"><freejoint name="root"/>
            <inertial pos="0 0 0" mass="5" diaginertia="0.2 0.3 0.4"/>
            <body name="arm" pos="0.3 0 0"><joint name="shoulder" type="ball"/>
              <inertial pos="0.2 0 0" mass="1" diaginertia="0.05 0.05 0.05"/></body>
          </body></worldbody></mujoco>"""
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "free_body.xml")
            with open(path, "w") as f:
                f.write(xml)
            model = ardl.load_mjcf(path)
            sim = ardl.Simulation(model, path)
        self.assertEqual((model.nq, model.nv), (11, 9))
        controller = ardl.FeedbackController(model, ardl.TrackingGains.uniform(model.nv, 5.0, 20.0))
        q_d, zero = sim.q, np.zeros(model.nv)
        sim.reset(q_d, np.full(model.nv, 0.2))  # pushed off
        for k in range(3000):
            sim.step(controller.compute(k * sim.period, sim.q, sim.qd, q_d, zero, zero))
        self.assertLess(np.abs(ardl.difference(model, q_d, sim.q)).max(), 1e-3)
        self.assertAlmostEqual(np.linalg.norm(sim.q[3:7]), 1.0, places=12)
        # The Jacobians of integrate and difference on the group, against central differences.
        q, v, h = sim.q, np.linspace(-1.0, 1.0, model.nv), 1e-6
        J_q, J_v = ardl.integrate_jacobians(model, q, v, 0.5)
        J_q0, J_q1 = ardl.difference_jacobians(model, q_d, q)
        end = ardl.integrate(model, q, v, 0.5)
        for k in range(model.nv):
            e = h * np.eye(model.nv)[k]
            fd_v = (ardl.difference(model, end, ardl.integrate(model, q, v + e, 0.5)) -
                    ardl.difference(model, end, ardl.integrate(model, q, v - e, 0.5))) / (2 * h)
            fd_q1 = (ardl.difference(model, q_d, ardl.integrate(model, q, e)) -
                     ardl.difference(model, q_d, ardl.integrate(model, q, -e))) / (2 * h)
            np.testing.assert_allclose(fd_v, J_v[:, k], rtol=0, atol=1e-8)
            np.testing.assert_allclose(fd_q1, J_q1[:, k], rtol=0, atol=1e-8)
        self.assertEqual(J_q.shape, (model.nv, model.nv))
        self.assertEqual(J_q0.shape, (model.nv, model.nv))

    def test_mujoco_parity_of_the_bundled_model(self):
        p = ardl.compare_with_mujoco(self.model, str(MODELS / "kuka_lwr4.xml"), 5)
        self.assertLess(p.mass_matrix_error, 1e-8)
        self.assertLess(p.bias_error, 1e-8)


class Learning(unittest.TestCase):
    """The learners and the semi-parametric controller from Python."""

    def test_rbf_network_fits_a_smooth_function(self):
        options = ardl.RbfNetworkOptions()
        options.input_lower, options.input_upper = -np.ones(2), np.ones(2)
        options.outputs, options.basis_count = 1, 128
        net = ardl.RbfNetwork(options)
        self.assertEqual(net.centres.shape, (2, 128))
        rng = np.random.default_rng(3)
        f = lambda x: np.array([np.sin(2 * x[0]) * np.cos(x[1])])  # noqa: E731
        for _ in range(3000):
            x = rng.uniform(-1, 1, 2)
            net.learn(x, f(x))
        test = rng.uniform(-0.8, 0.8, (200, 2))
        rms = np.sqrt(np.mean([(net.predict(x) - f(x))[0] ** 2 for x in test]))
        self.assertLess(rms, 0.05)
        self.assertEqual(net.weights.shape, (1, 128))

    def test_gaussian_mixture_regression_of_a_line(self):
        options = ardl.IncrementalGaussianMixtureOptions()
        options.inputs, options.outputs = 1, 1
        options.range = np.array([2.0, 2.0])
        mixture = ardl.IncrementalGaussianMixture(options)
        rng = np.random.default_rng(4)
        for _ in range(2000):
            x = rng.uniform(-1, 1)
            mixture.learn(np.array([x, 0.5 * x + 0.2]))
        self.assertGreaterEqual(mixture.components, 1)
        for x in (-0.5, 0.0, 0.5):
            self.assertAlmostEqual(mixture.predict(np.array([x]))[0], 0.5 * x + 0.2, delta=0.02)

    def test_derivatives_match_central_differences(self):
        model = lwr()
        ws = ardl.Workspace(model)
        rng = np.random.default_rng(5)
        q, qd, qdd = (rng.uniform(-1, 1, model.nv) for _ in range(3))
        dq, dqd = ardl.inverse_dynamics_derivatives(model, ws, q, qd, qdd)
        h = 1e-6
        for j in range(model.nv):
            e = np.zeros(model.nv)
            e[j] = h
            column_q = (ardl.inverse_dynamics(model, ws, q + e, qd, qdd) - ardl.inverse_dynamics(model, ws, q - e, qd, qdd)) / (2 * h)
            column_qd = (ardl.inverse_dynamics(model, ws, q, qd + e, qdd) - ardl.inverse_dynamics(model, ws, q, qd - e, qdd)) / (2 * h)
            np.testing.assert_allclose(dq[:, j], column_q, atol=1e-6 * max(1.0, np.abs(column_q).max()))
            np.testing.assert_allclose(dqd[:, j], column_qd, atol=1e-6 * max(1.0, np.abs(column_qd).max()))

    def test_semi_parametric_controller_learns_unmodelled_friction(self):
        model = lwr()
        n = model.nv
        layout = ardl.ParameterLayout.inertial(model)
        base = ardl.compute_base_parameters(model, layout)
        dt = 1e-3
        w = 2 * np.pi * (0.2 + 0.05 * np.arange(n))
        phase = 0.9 * np.arange(n)
        def reference(t):
            return 0.4 * np.sin(w * t + phase), 0.4 * w * np.cos(w * t + phase), -0.4 * w * w * np.sin(w * t + phase)
        samples = [reference(t) for t in np.linspace(0, 10, 200, endpoint=False)]
        Q, Qd, Qdd = (np.column_stack([s[k] for s in samples]) for k in range(3))
        gains = ardl.TrackingGains.uniform(n, 10.0, 1.0)
        gains.kd = ardl.inertia_scaled_feedback_gains(model, Q, 20.0, dt)
        X = np.vstack([Q, Qd, Qdd])
        span = X.max(axis=1) - X.min(axis=1)
        for kind in ("rbf_network", "gaussian_mixture"):
            options = ardl.SemiParametricOptions()
            composite = options.composite
            composite.dt = dt
            composite.p0_diagonal = ardl.mass_normalized_adaptation_gains(model, layout, base, Q, Qd, Qdd, 1.0)
            composite.lambda0, composite.k0 = 0.1, 10.0 * composite.p0_diagonal.max()
            options.composite = composite
            options.control_input = ardl.ResidualInput.Desired
            if kind == "rbf_network":
                rbf = ardl.RbfNetworkOptions()
                rbf.input_lower, rbf.input_upper = X.min(axis=1) - 0.5 * span, X.max(axis=1) + 0.5 * span
                rbf.outputs, rbf.basis_count, rbf.p0 = n, 64, 1.0
                controller = ardl.SemiParametricController.with_rbf_network(model, layout, base, gains, rbf, options)
            else:
                mixture = ardl.IncrementalGaussianMixtureOptions()
                mixture.inputs, mixture.outputs = 3 * n, n
                mixture.range = np.concatenate([2 * span, np.full(n, 1.0)])
                controller = ardl.SemiParametricController.with_gaussian_mixture(model, layout, base, gains, mixture, options)
            self.assertEqual(controller.name, "semi_parametric_" + kind)
            self.assertEqual(controller.residual_model.name, kind)
            ws = ardl.Workspace(model)
            friction = np.array([0.8, 0.8, 0.5, 0.5, 0.05, 0.05, 0.01])
            q, qd, _ = reference(0.0)
            tau_previous = np.zeros(n)
            feedback = []
            for k in range(5000):
                q_d, qd_d, qdd_d = reference(k * dt)
                controller.learning = k >= 1000
                tau = controller.compute(k * dt, q, qd, q_d, qd_d, qdd_d)
                controller.learn(tau if k == 0 else tau_previous)
                feedback.append(np.linalg.norm(controller.feedback))
                tau_previous = tau
                qd = qd + dt * ardl.forward_dynamics(model, ws, q, qd, tau - friction * qd)
                q = q + dt * qd
            first, last = np.sqrt(np.mean(np.square(feedback[:1000]))), np.sqrt(np.mean(np.square(feedback[-1000:])))
            self.assertLess(last, 0.2 * first, kind)
            self.assertEqual(controller.residual_prediction.shape, (n,))


class Errors(unittest.TestCase):
    def setUp(self):
        self.model = lwr()
        self.ws = ardl.Workspace(self.model)

    def test_wrong_length_is_a_dimension_error_naming_the_argument(self):
        with self.assertRaises(ardl.DimensionError) as c:
            ardl.mass_matrix(self.model, self.ws, np.zeros(6))
        self.assertIn("q", str(c.exception))
        self.assertIn("model.nq() = 7", str(c.exception))
        self.assertIsInstance(c.exception, ardl.Error)
        self.assertIsInstance(c.exception, RuntimeError)

    def test_wrong_number_of_dimensions_is_a_dimension_error(self):
        with self.assertRaises(ardl.DimensionError) as c:
            ardl.gravity_torques(self.model, self.ws, np.zeros((7, 1)))
        self.assertIn("q must be a 1-D array, got shape (7, 1)", str(c.exception))

    def test_nan_is_a_non_finite_error(self):
        q = np.zeros(7)
        q[3] = np.nan
        with self.assertRaises(ardl.NonFiniteError) as c:
            ardl.inverse_dynamics(self.model, self.ws, q, np.zeros(7), np.zeros(7))
        self.assertIn("q[3]", str(c.exception))

    def test_non_numeric_input_is_a_type_error(self):
        with self.assertRaises(TypeError):
            ardl.gravity_torques(self.model, self.ws, ["a"] * 7)

    def test_bad_files_are_model_errors_with_the_line(self):
        with self.assertRaises(ardl.ModelError) as c:
            ardl.load_urdf_string("<robot name='r'><link name='a'/><joint name='j' type='revolute'>"
                                  "<parent link='a'/><child link='missing'/></joint></robot>", "bad.urdf")
        self.assertIn("bad.urdf", str(c.exception))
        with self.assertRaises(ardl.ModelError):
            ardl.load_urdf("/nonexistent/robot.urdf")

    def test_configuration_operations(self):
        q0 = ardl.random_configuration(self.model, seed=3)
        self.assertTrue(np.all(q0 >= self.model.lower_position_limits()))
        self.assertTrue(np.all(q0 <= self.model.upper_position_limits()))
        v = np.linspace(-1.0, 1.0, 7)
        q1 = ardl.integrate(self.model, q0, v, 0.1)
        np.testing.assert_allclose(q1, q0 + 0.1 * v, rtol=0, atol=1e-15)
        np.testing.assert_allclose(ardl.difference(self.model, q0, q1), 0.1 * v, rtol=0, atol=1e-14)
        np.testing.assert_array_equal(ardl.neutral_configuration(self.model), np.zeros(7))
        np.testing.assert_array_equal(ardl.normalize(self.model, q0), q0)  # no continuous joint
        with self.assertRaises(ardl.DimensionError):
            ardl.integrate(self.model, q0, np.zeros(6))

    def test_rotations(self):
        w = np.array([0.3, -0.2, 0.9])
        R = ardl.rotation_exp(w)
        np.testing.assert_allclose(R.T @ R, np.eye(3), rtol=0, atol=1e-15)
        np.testing.assert_allclose(ardl.rotation_log(R), w, rtol=0, atol=1e-15)
        Jr = ardl.rotation_right_jacobian(w)
        h = 1e-6
        for k in range(3):  # exp(w + dw) = exp(w) exp(J_r dw)
            dw = h * np.eye(3)[k]
            fd = (ardl.rotation_log(R.T @ ardl.rotation_exp(w + dw)) -
                  ardl.rotation_log(R.T @ ardl.rotation_exp(w - dw))) / (2 * h)
            np.testing.assert_allclose(fd, Jr[:, k], rtol=0, atol=1e-9)
        np.testing.assert_allclose(Jr @ ardl.rotation_right_jacobian_inverse(w), np.eye(3), rtol=0, atol=1e-14)
        with self.assertRaises(ardl.DimensionError):
            ardl.rotation_exp(np.zeros(4))
        with self.assertRaises(ardl.InvalidArgumentError):
            ardl.rotation_log(2.0 * np.eye(3))
        xi = np.array([0.3, -0.2, 0.9, 1.0, -2.0, 0.5])
        T = ardl.pose_exp(xi)
        np.testing.assert_allclose(T[:3, :3], R, rtol=0, atol=1e-15)
        np.testing.assert_allclose(ardl.pose_log(T), xi, rtol=0, atol=1e-14)
        np.testing.assert_allclose(ardl.pose_right_jacobian(xi) @ ardl.pose_right_jacobian_inverse(xi), np.eye(6),
                                   rtol=0, atol=1e-14)
        with self.assertRaises(ardl.DimensionError):
            ardl.pose_log(np.eye(3))

    def test_load_mjcf_matches_mujoco(self):
        if not hasattr(ardl, "load_mjcf"):
            self.skipTest("built without ardl::sim")
        path = str(MODELS / "kuka_lwr4.xml")
        m = ardl.load_mjcf(path)
        self.assertEqual(m.nv, 7)
        p = ardl.compare_with_mujoco(m, path, 5)
        self.assertLess(p.mass_matrix_error, 1e-12)
        self.assertLess(p.bias_error, 1e-12)

    def test_mimic_joints_are_refused_unless_loaded_as_independent(self):
        path = os.path.join(os.path.dirname(__file__), "..", "data", "bad", "mimic_joint.urdf")
        with self.assertRaises(ardl.ModelError) as c:
            ardl.load_urdf(path)
        self.assertIn("finger_joint2", str(c.exception))
        m = ardl.load_urdf(path, mimic_joints="independent")
        self.assertEqual(m.nv, 2)
        self.assertIn("[mimic joint]", m.diagnostics[0])
        with self.assertRaises(ardl.InvalidArgumentError):
            ardl.load_urdf(path, mimic_joints="coupled")

    def test_singular_mass_matrix_is_a_physical_consistency_error(self):
        theta = self.model.parameters
        theta[60:] = 0.0  # a massless wrist
        with self.assertRaises(ardl.PhysicalConsistencyError) as c:
            ardl.forward_dynamics(self.model, self.ws, np.zeros(7), np.zeros(7), np.zeros(7), theta)
        self.assertIn("lwr_joint_7", str(c.exception))
        self.assertIsInstance(c.exception, ardl.ModelError)

    def test_unknown_names_are_invalid_argument_errors(self):
        with self.assertRaises(ardl.InvalidArgumentError):
            self.model.joint_index("no_such_joint")

    def test_workspace_of_another_model_is_refused(self):
        other = ardl.load_urdf(str(TWO_LINK))
        with self.assertRaises(ardl.Error):
            ardl.mass_matrix(self.model, ardl.Workspace(other), np.zeros(7))


if __name__ == "__main__":
    unittest.main()
