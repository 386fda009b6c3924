"""The Python twin of engine/io/ResultSchema.hpp: the names of everything gyrify writes (the
result file of a run, the phase map of a sweep, the plate model's result), the run statuses, the
sweep point states and the exit codes, and small readers built on them. The plotting tools read
results through this module (some study and benchmark scripts still spell names themselves); tests/repository/check_repository.py checks that it agrees with the C++
header entry for entry. Change both together.

    import gyrify_result as gr
    with gr.Result("quickstart.h5") as r:
        print(r.theta_c, r.status, r.steps(gr.step.mean_sq_curvature)[-1])

The names need nothing beyond Python; the readers need h5py and numpy, imported where they are
used (a tool asks for them first, through tools/_require.py).
"""


class dataset:
    """Datasets of a run's result file."""

    scene = '/scene'
    status = '/status'
    mesh = '/mesh'
    mesh_nodes = '/mesh/nodes'
    mesh_cells = '/mesh/cells'
    mesh_region = '/mesh/region'
    steps = '/steps'
    fields = '/fields'
    field_theta = '/fields/theta'
    field_displacement = '/fields/displacement'
    field_spectrum = '/fields/spectrum'
    # The stress state of every cell at each stored field, at the cell's centre:
    # [n_stored][n_cells][4] sigma_xx, sigma_yy, sigma_xy, sigma_zz; the others [n_stored][n_cells].
    field_cauchy_stress = '/fields/cauchy_stress'
    field_pressure = '/fields/pressure'
    field_von_mises = '/fields/von_mises'
    field_elastic_J = '/fields/elastic_J'
    field_growth = '/fields/growth'
    bifurcation = '/bifurcation'
    bifurcation_theta = '/bifurcation/theta'
    bifurcation_negative_eigenvalue = '/bifurcation/negative_eigenvalue'
    bifurcation_negative_eigenvalue_count = '/bifurcation/negative_eigenvalue_count'
    bifurcation_mode = '/bifurcation/mode'
    newton = '/newton'
    newton_step = '/newton/step'
    newton_iteration = '/newton/iteration'
    newton_residual = '/newton/residual'
    timings = '/timings'
    checkpoint = '/checkpoint'
    checkpoint_displacement = '/checkpoint/displacement'
    checkpoint_spectrum = '/checkpoint/spectrum'
    checkpoint_previous_displacement = '/checkpoint/previous_displacement'
    # The view file <stem>.viz.h5 for ParaView: one dataset per stored field k in each group
    # (view_field_path).
    view = '/viz'
    view_cells = '/viz/cells'
    view_region = '/viz/region'
    view_points = '/viz/points'
    view_displacement = '/viz/displacement'
    view_cauchy_stress = '/viz/cauchy_stress'  # [n_cells][6] xx, yy, zz, xy, 0, 0 (VTK's order)
    view_pressure = '/viz/pressure'
    view_von_mises = '/viz/von_mises'
    view_elastic_J = '/viz/elastic_J'
    view_growth = '/viz/growth'
    view_mode = '/viz/critical_mode'


class step:
    """The series under /steps/, one value per accepted growth step."""

    theta = 'theta'
    increment = 'increment'
    newton_iterations = 'newton_iterations'
    linear_iterations = 'linear_iterations'
    descent_iterations = 'descent_iterations'
    converged_by_descent = 'converged_by_descent'
    cuts = 'cuts'
    wall_seconds = 'wall_seconds'
    residual_norm = 'residual_norm'
    energy = 'energy'
    min_det_F = 'min_det_F'
    negative_eigenvalues = 'negative_eigenvalues'
    active_contacts = 'active_contacts'
    stability_tested = 'stability_tested'
    negative_eigenvalue = 'negative_eigenvalue'
    branch_switched = 'branch_switched'
    contour_length = 'contour_length'
    mean_sq_curvature = 'mean_sq_curvature'
    mean_thickness = 'mean_thickness'
    sulcal_thickness = 'sulcal_thickness'
    gyral_thickness = 'gyral_thickness'
    mean_wavenumber = 'mean_wavenumber'
    mean_wavelength = 'mean_wavelength'
    self_intersections = 'self_intersections'
    folds = 'folds'


class attribute:
    """Attributes on the root group of a run's result file."""

    program = 'program'
    git_hash = 'git_hash'
    build_type = 'build_type'
    ranks = 'ranks'
    date = 'date'
    host = 'host'
    scene_hash = 'scene_hash'
    scene_path = 'scene_path'
    scene_source = 'scene_source'
    seed = 'seed'
    initial_state = 'initial_state'
    terms = 'terms'
    linear_route = 'linear_route'
    resumed_at = 'resumed_at'
    sweep_path = 'sweep_path'
    sweep_index = 'sweep_index'
    sweep_parameters = 'sweep_parameters'
    theta_c = 'theta_c'
    theta_c_reason = 'theta_c_reason'
    theta_c_low = 'theta_c_low'
    theta_c_high = 'theta_c_high'
    theta_c_between_steps = 'theta_c_between_steps'
    theta_c_bracket_solves = 'theta_c_bracket_solves'
    curvature_threshold = 'curvature_threshold'
    theta_bifurcation = 'theta_bifurcation'
    theta_bifurcation_reason = 'theta_bifurcation_reason'
    theta_bifurcation_low = 'theta_bifurcation_low'
    theta_bifurcation_high = 'theta_bifurcation_high'
    theta_bifurcation_eigenvalue = 'theta_bifurcation_eigenvalue'
    theta_bifurcation_wavelength = 'theta_bifurcation_wavelength'
    bifurcation_eigen_iterations = 'bifurcation_eigen_iterations'
    bifurcation_factorizations = 'bifurcation_factorizations'
    bifurcation_method = 'bifurcation_method'
    effect_noise = 'effect_noise'
    effect_contact = 'effect_contact'
    effect_noise_time_share = 'effect_noise_time_share'
    effect_contact_time_share = 'effect_contact_time_share'
    branch_switching_failure = 'branch_switching_failure'
    last_converged_theta = 'last_converged_theta'
    accepted_steps = 'accepted_steps'
    step_cuts = 'step_cuts'
    cpu_seconds = 'cpu_seconds'
    peak_memory_bytes = 'peak_memory_bytes'
    newton_tolerance = 'newton_tolerance'
    newton_rel_tolerance = 'newton_rel_tolerance'
    stop_reason = 'stop_reason'
    checkpoint_theta = 'checkpoint_theta'
    checkpoint_increment = 'checkpoint_increment'
    checkpoint_steps = 'checkpoint_steps'
    checkpoint_cuts = 'checkpoint_cuts'
    checkpoint_previous_theta = 'checkpoint_previous_theta'
    checksum = 'checksum'


class timing:
    """The datasets under /timings/ (seconds)."""

    total = 'total'
    setup = 'setup'
    energy = 'energy'
    assemble_residual = 'assemble_residual'
    assemble_jacobian = 'assemble_jacobian'
    bifurcation = 'bifurcation'
    direct_analysis = 'direct_analysis'
    direct_factorization = 'direct_factorization'
    direct_solve = 'direct_solve'
    stress_fields = 'stress_fields'
    term_prefix = 'term_'
    phases = (total, setup, energy, assemble_residual, assemble_jacobian, bifurcation, direct_analysis,
              direct_factorization, direct_solve, stress_fields)


class term:
    """The assembly terms (the attribute terms, the timings term_<name>)."""

    elastic_growth = 'elastic_growth'
    noise = 'noise'
    contact = 'contact'


class group:
    """The observable groups of the scene key observables.compute."""

    contour_length = 'contour_length'
    curvature = 'curvature'
    thickness = 'thickness'
    spectrum = 'spectrum'
    self_intersections = 'self_intersections'
    folds = 'folds'
    bifurcation = 'bifurcation'
    all = (contour_length, curvature, thickness, spectrum, self_intersections, folds, bifurcation)


class bifurcation_method:
    """The values of the attribute bifurcation_method: how theta_bifurcation was found."""

    inertia = 'inertia'
    eigensolver = 'eigensolver'
    failed = 'failed'


class status:
    """The run status (/status): "running", "converged" or "<kind> at theta = ..."."""

    running = 'running'
    converged = 'converged'
    failed = 'failed'
    failed_after = 'failed after the step'
    interrupted = 'interrupted'
    failed_to_finish = 'failed to finish'


class exit_code:
    """Process exit codes of gyrify."""

    converged = 0
    usage = 2
    failed = 3
    interrupted = 4
    incomplete = 5


class point_state:
    """Where a sweep point stands; its value is its code in a phase map's /status."""

    done = 0
    failed = 1
    pending = 2
    running = 3
    interrupted = 4


status_codes_text = '0 done, 1 failed, 2 pending (missing), 3 running, 4 interrupted'


class extrapolation_method:
    """How a phase map's cell was extrapolated to the refined mesh; its code in /<quantity>_method."""

    none = 0
    richardson = 1
    linear = 2


extrapolation_codes_text = '0 none (one mesh), 1 richardson, 2 linear'


class phase_map:
    """The phase map of a sweep (gyrify sweep reduce)."""

    T0 = '/T0'
    A = '/A'
    A_over_T0 = '/A_over_T0'
    a_axis = '/a_axis'
    seed = '/seed'
    status = '/status'
    point_index = '/point_index'
    std_suffix = '_std'
    count_suffix = '_count'
    per_seed_suffix = '_per_seed'
    resolution = '/resolution'
    cell_size = '/h'
    cells = '/cells'
    status_by_resolution = '/status_by_resolution'
    by_resolution_suffix = '_by_resolution'
    per_seed_by_resolution_suffix = '_per_seed_by_resolution'
    extrapolated_suffix = '_extrapolated'
    error_suffix = '_error'
    order_suffix = '_order'
    method_suffix = '_method'
    resolution_key = 'resolution_key'
    extrapolation_codes = 'extrapolation_codes'
    a_axis_name = 'a_axis'
    status_codes = 'status_codes'
    sweep_text = 'sweep_text'
    points = 'points'
    points_done = 'points_done'
    points_failed = 'points_failed'
    points_missing = 'points_missing'
    failures = 'failures'
    quantities = ("theta_c", "theta_bifurcation", "wavelength", "thickness_ratio", "folds")


class plate:
    """The result of the plate model (gyrify stability)."""

    command = 'command'
    length = 'length'
    kappa0 = 'kappa0'
    kappa1 = 'kappa1'
    kappa_ratio = 'kappa_ratio'
    E_hat = 'E_hat'
    gamma = 'gamma'
    modes = 'modes'
    gamma_c = 'gamma_c'
    convergence_modes = '/convergence/modes'
    convergence_gamma_c = '/convergence/gamma_c'
    eigenvalues = '/modes/eigenvalues'
    x = '/modes/x'
    profiles = '/modes/profiles'
    coefficients = '/modes/coefficients'


class bilayer:
    """The linear stability of the bilayer (gyrify stability --bilayer)."""

    command = 'command'
    width = 'width'
    height = 'height'
    thickness = 'cortical_thickness'
    E_gray = 'E_gray'
    nu_gray = 'nu_gray'
    E_white = 'E_white'
    nu_white = 'nu_white'
    degree = 'degree'
    gray_elements = 'gray_elements'
    white_grading = 'white_grading'
    subdivisions = 'subdivisions'
    critical_k = 'critical_k'
    critical_wavelength = 'critical_wavelength'
    critical_theta_b = 'critical_theta_b'
    box_n = 'box_n'
    box_wavelength = 'box_wavelength'
    box_theta_b = 'box_theta_b'
    probe_theta = 'probe_theta'
    uniform_eigenvalue = 'uniform_eigenvalue'
    scan_k = '/scan/k'
    scan_theta_b = '/scan/theta_b'
    admitted_n = '/admitted/n'
    admitted_k = '/admitted/k'
    admitted_wavelength = '/admitted/wavelength'
    admitted_theta_b = '/admitted/theta_b'
    admitted_eigenvalue = '/admitted/eigenvalue'
    mode_y = '/mode/y'
    mode_U = '/mode/U'
    mode_V = '/mode/V'
    critical_mode_U = '/critical_mode/U'
    critical_mode_V = '/critical_mode/V'


def view_field_path(group, k):
    """'/viz/points/000012': the dataset of stored field k in a view group."""
    return f"{group}/{k:06d}"


def step_path(name):
    """"/steps/<name>"."""
    return f"{dataset.steps}/{name}"


def run_status(text):
    """The kind of a /status text: status.running, .converged, .interrupted or .failed."""
    if text in (status.running, status.converged):
        return text
    return status.interrupted if text.startswith(status.interrupted) else status.failed


def first_crossing(theta, series, threshold):
    """theta_c's rule (engine/observables/SurfaceObservables.hpp): the first growth at which
    series >= threshold, interpolated linearly from the step before; theta[0] if the first
    sample reaches it; NaN if none does."""
    import numpy as np
    theta, series = np.asarray(theta, float), np.asarray(series, float)
    for i, value in enumerate(series):
        if not value >= threshold:
            continue
        if i == 0 or value == threshold or not np.isfinite(series[i - 1]):
            return float(theta[i])
        f = (threshold - series[i - 1]) / (value - series[i - 1])
        return float(theta[i - 1] + f * (theta[i] - theta[i - 1]))
    return float("nan")


def _empty():
    import numpy as np
    return np.array([])


def text(value):
    """An HDF5 string (bytes or str) as str."""
    return value.decode() if isinstance(value, bytes) else str(value)


class Result:
    """A run's result file (or its .partial / .checkpoint), read-only."""

    def __init__(self, path):
        import h5py
        self.path = path
        self.file = h5py.File(path, "r")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.file.close()

    def attr(self, name, default=None):
        value = self.file.attrs.get(name, default)
        return text(value) if isinstance(value, (bytes, str)) else value

    def has(self, path):
        return path in self.file

    def steps(self, name):
        """The /steps/<name> series (empty if the run did not record it)."""
        path = step_path(name)
        return self.file[path][()] if path in self.file else _empty()

    @property
    def scene(self):
        return text(self.file[dataset.scene][()])

    @property
    def status(self):
        return text(self.file[dataset.status][()])

    @property
    def theta_c(self):
        return float(self.attr(attribute.theta_c, float("nan")))

    @property
    def theta_bifurcation(self):
        return float(self.attr(attribute.theta_bifurcation, float("nan")))

    @property
    def field_thetas(self):
        return self.file[dataset.field_theta][()] if dataset.field_theta in self.file else _empty()

    def displacement(self, k):
        """The k-th stored displacement field, [n_nodes][2]."""
        return self.file[dataset.field_displacement][k]

    def mesh(self):
        """(nodes [n][2], cells [m][4] or [m][9] (mesh.order 2), region [m])."""
        f = self.file
        return f[dataset.mesh_nodes][()], f[dataset.mesh_cells][()], f[dataset.mesh_region][()]

    def timings(self):
        g = self.file.get(dataset.timings)
        return {k: float(g[k][()]) for k in g} if g is not None else {}


class PhaseMap:
    """A sweep's phase map: axes, per-quantity means over seeds and their spread, point states."""

    def __init__(self, path):
        import h5py
        with h5py.File(path, "r") as f:
            self.T0 = f[phase_map.T0][()]
            self.A = f[phase_map.A][()]
            self.A_over_T0 = f[phase_map.A_over_T0][()]
            self.a_axis = f[phase_map.a_axis][()]
            self.a_axis_name = text(f.attrs[phase_map.a_axis_name])
            self.seed = f[phase_map.seed][()]
            self.status = f[phase_map.status][()]
            self.point_index = f[phase_map.point_index][()]
            self.mean, self.std, self.count, self.per_seed = {}, {}, {}, {}
            for q in phase_map.quantities:
                self.mean[q] = f["/" + q][()]
                self.std[q] = f["/" + q + phase_map.std_suffix][()]
                self.count[q] = f["/" + q + phase_map.count_suffix][()]
                self.per_seed[q] = f["/" + q + phase_map.per_seed_suffix][()]
            # With a mesh axis: the per-resolution means and the extrapolation (else None/empty).
            self.resolution = f[phase_map.resolution][()] if phase_map.resolution in f else None
            self.h = f[phase_map.cell_size][()] if phase_map.cell_size in f else None
            self.by_resolution, self.extrapolated, self.error, self.order, self.method = {}, {}, {}, {}, {}
            if self.resolution is not None:
                for q in phase_map.quantities:
                    self.by_resolution[q] = f["/" + q + phase_map.by_resolution_suffix][()]
                    self.extrapolated[q] = f["/" + q + phase_map.extrapolated_suffix][()]
                    self.error[q] = f["/" + q + phase_map.error_suffix][()]
                    self.order[q] = f["/" + q + phase_map.order_suffix][()]
                    self.method[q] = f["/" + q + phase_map.method_suffix][()]
            self.attrs = {k: text(v) if isinstance(v, (bytes, str)) else v for k, v in f.attrs.items()}
