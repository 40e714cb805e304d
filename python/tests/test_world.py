"""The World from Python: numpy views of its own memory, stepping with callbacks and
controllers, walls by handle, contacts, cell averages, errors as exceptions."""

import math
import os
import signal

import numpy as np
import pytest

import sandwall as sw


def two_spheres_on_a_floor():
    w = sw.World()
    w.add_material(sw.Material())
    w.add_spheres(np.array([[0.0, 0.6e-3, 0.0], [1.2e-3, 0.6e-3, 0.0]]), np.array([0.5e-3, 0.5e-3]))
    w.add_wall(sw.plane_wall("floor", (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)))
    w.settings.gravity = (0.0, -9.81, 0.0)
    w.settings.threads = 1
    return w


def test_views_are_the_worlds_memory():
    w = two_spheres_on_a_floor()
    w.prepare()
    position, velocity = w.position, w.velocity
    assert position.shape == (2, 3) and velocity.flags.writeable
    assert np.shares_memory(position, w.position), "two views of one array"
    # A velocity written through the view is the World's: a sphere out of reach of
    # everything moves by exactly v·dt per step along x (nothing acts along x).
    w.settings.gravity = (0.0, 0.0, 0.0)
    w.position[1] = (5e-3, 5e-3, 0.0)
    w.invalidate_neighbors()
    velocity[1, 0] = 0.01
    x0 = w.position[1, 0]
    w.step()
    assert w.position[1, 0] == x0 + 0.01 * w.time_step
    assert w.velocity[1, 0] == 0.01
    # Derived quantities are read-only views (radius and mass change together).
    with pytest.raises(ValueError):
        w.radius[0] = 1.0
    w.set_radii(np.array([0.4e-3, 0.5e-3]))
    assert w.radius[0] == 0.4e-3
    assert w.mass[0] == pytest.approx(w.mass[1] * 0.8**3, rel=1e-12)


def test_what_would_move_the_arrays_is_refused_while_a_view_is_held():
    # A view read after remove_spheres read freed memory, and writes to it succeeded.
    w = two_spheres_on_a_floor()
    position = w.position
    corner = position[1:, :2]  # a slice hangs on the view
    del position
    for change in (lambda: w.remove_spheres(np.array([True, False])),
                   lambda: w.add_sphere((0.0, 5e-3, 0.0), 0.5e-3),
                   lambda: w.add_spheres(np.array([[0.0, 5e-3, 0.0]]), np.array([0.5e-3])),
                   w.sort_spatially):
        with pytest.raises(sw.InputError, match=r"views of the World's sphere arrays \(position\) are still held"):
            change()
    assert w.sphere_count == 2
    del corner
    assert w.remove_spheres(np.array([True, False])) == 1
    assert w.position.shape == (1, 3)  # a fresh view after


def test_angles_and_wall_indices_are_checked():
    m = sw.Material()
    with pytest.raises(sw.InputError, match=r"friction angle in radians.*math.radians\(30\)"):
        m.friction_angle = 30
    with pytest.raises(sw.InputError):
        m.friction_angle = -0.1
    m.friction_angle = math.radians(30)
    assert m.friction_angle == math.radians(30)
    surface = sw.WallSurface()
    with pytest.raises(sw.InputError, match="WallSurface.friction_angle"):
        surface.friction_angle = math.pi / 2
    w = two_spheres_on_a_floor()
    with pytest.raises(sw.InputError, match=r"no wall -1 \(indices 0 to 0\)"):
        w.wall(-1)
    with pytest.raises(sw.InputError, match=r"no wall 1 \(indices 0 to 0\)"):
        w.wall(1)
    with pytest.raises(sw.InputError, match="not a float"):
        w.wall(0.5)
    assert w.wall(0).name == "floor"


def test_run_calls_back_every_n_steps_and_stops_on_false():
    w = two_spheres_on_a_floor()
    seen = []

    def callback(world):
        seen.append(world.step_count)
        return world.step_count < 300

    assert w.run(1000, callback, every=100) == 300
    assert seen == [100, 200, 300]


def test_python_controller_moves_a_wall_each_step():
    # A controller sets a wall's velocity in stage 4 of each step; the wall then moves
    # by exactly v·dt per step.
    w = two_spheres_on_a_floor()
    w.add_wall(sw.plane_wall("lid", (0.0, 5e-3, 0.0), (0.0, -1.0, 0.0)))
    lid = w.wall("lid")
    calls = []

    def servo(world):
        calls.append(world.step_count)
        world.wall("lid").velocity = (0.0, -0.02, 0.0)

    w.add_controller(servo)
    w.run(50)
    assert len(calls) == 50
    assert lid.translation[1] == pytest.approx(-0.02 * w.time_step * 50, rel=1e-9)
    assert lid.index == 1 and w.wall(1).name == "lid"


def test_spheres_settle_on_the_floor_and_the_floor_carries_them():
    w = two_spheres_on_a_floor()
    # Heavy damping: with Table 1's α_d = 0.08 a lone grain bounces for a long time.
    w.settings.local_damping = 0.7
    w.run(20000)
    weight = float(np.sum(w.mass)) * 9.81
    # At rest on the floor (measured: landed by step 16,000, the floor's force within
    # 1.1e-9 of the weight at 20,000): the floor carries the weight.
    assert w.wall("floor").contact_count == 2
    assert w.wall("floor").force[1] == pytest.approx(-weight, rel=1e-6)
    assert w.contacts()["first"].size == 0, "the spheres 1.2 mm apart do not touch"


def test_contacts_of_two_touching_spheres():
    w = sw.World()
    w.add_material(sw.Material())
    w.add_spheres(np.array([[0.0, 0.0, 0.0], [0.99e-3, 0.0, 0.0]]), np.array([0.5e-3, 0.5e-3]))
    w.settings.threads = 1
    w.step()
    c = w.contacts()
    assert list(c["first"]) == [0] and list(c["second"]) == [1]
    # The branch vector joins the centres as they are now (pushed apart by one step).
    assert np.array_equal(c["branch"][0], w.position[1] - w.position[0])
    assert 0.99e-3 < c["branch"][0, 0] < 1.0e-3
    # The pair repels: the force on the second sphere points along +x, and it is the
    # force the second sphere feels.
    assert c["force_on_second"][0, 0] > 0.0
    assert c["force_on_second"][0, 0] == pytest.approx(w.force[1, 0], rel=1e-12)


def test_cell_average_counts_the_solid_inside_the_cell_exactly():
    w = sw.World()
    w.add_material(sw.Material())
    r = 0.5e-3
    w.add_spheres(np.array([[0.0, 0.0, 0.0], [5e-3, 0.0, 0.0]]), np.array([r, r]))
    whole = w.cell_average([-2 * r, -2 * r, -2 * r], [2 * r, 2 * r, 2 * r])
    solid = 4.0 / 3.0 * math.pi * r**3
    assert whole["spheres"] == 1
    assert whole["volume"] == pytest.approx((4 * r) ** 3, rel=1e-12)
    assert whole["solid_volume"] == pytest.approx(solid, rel=1e-12)
    assert whole["void_ratio"] == pytest.approx((4 * r) ** 3 / solid - 1.0, rel=1e-12)
    # A cell through the centre holds half the sphere's solid (the closed form of the
    # analysis's own tests, to its ~1e-12).
    half = w.cell_average([0.0, -2 * r, -2 * r], [2 * r, 2 * r, 2 * r])
    assert half["solid_volume"] == pytest.approx(0.5 * solid, rel=1e-10)
    assert half["stress"].shape == (3, 3) and not half["stress"].any(), "no contact, no stress"
    empty = w.cell_average([2e-3, 2e-3, 2e-3], [3e-3, 3e-3, 3e-3])
    assert empty["spheres"] == 0 and empty["solid_volume"] == 0.0
    with pytest.raises(sw.InputError, match="lower corner"):
        w.cell_average([0.0, 0.0, 0.0], [0.0, 1e-3, 1e-3])


def test_errors_are_exceptions_with_the_message():
    w = two_spheres_on_a_floor()
    with pytest.raises(sw.InputError, match="no wall named 'roof'"):
        w.wall("roof")
    with pytest.raises(sw.InputError, match=r"shape \(N, 3\)"):
        w.add_spheres(np.zeros((2, 2)), np.ones(2))
    bad = sw.World()
    bad.add_material(sw.Material())
    with pytest.raises(sw.InputError, match="radius"):
        bad.add_sphere((0.0, 0.0, 0.0), -1.0)
        bad.prepare()


def test_ctrl_c_stops_stepping_between_two_steps():
    w = two_spheres_on_a_floor()

    def interrupt(world):
        os.kill(os.getpid(), signal.SIGINT)

    w.add_controller(interrupt)
    with pytest.raises(KeyboardInterrupt):
        w.run(1000)
    assert w.step_count == 1, "the step under way finishes, no further one starts"
    # Python's own handler is back: a later SIGINT is Python's KeyboardInterrupt.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(1000):
            pass


def test_saw_tooth_and_mesh_walls_build():
    w = sw.World()
    w.add_material(sw.Material())
    wall = sw.saw_tooth_wall("grooves", height=0.5e-3, spacing=1e-3, inclination=sw.radians(45.0), length=10e-3,
                             width=2e-3, overhang=1e-3)
    assert w.add_wall(wall) == 0
    triangle = np.array([[[0.0, 0.0, 0.0], [0.0, 0.0, 1e-3], [1e-3, 0.0, 0.0]]])
    assert w.add_wall(sw.mesh_wall("plate", triangle)) == 1
    with pytest.raises(sw.InputError, match=r"\(T, 3, 3\)"):
        sw.mesh_wall("bad", np.zeros((1, 3)))


def test_a_profile_wall_holds_a_sphere_on_its_highest_point():
    # A ridge at x = 1 mm, 0.2 mm above the floor: a sphere resting on it touches one
    # feature, pushed up; x going back (an overhang) is refused naming the point.
    w = sw.World()
    w.add_material(sw.Material())
    ridge = np.array([[0.0, 0.1e-3], [1e-3, 0.3e-3], [2e-3, 0.1e-3]])
    w.add_wall(sw.profile_wall("ridge", ridge, width=2e-3, overhang=1e-3))
    r = 0.2e-3
    w.add_sphere((1e-3, 0.2e-3 + r - 1e-7, 1e-3), r)
    w.settings.time_step = 1e-8
    w.step()
    assert w.wall("ridge").contact_count == 1
    assert w.wall("ridge").force[1] < 0.0
    with pytest.raises(sw.InputError, match="point 3"):
        sw.profile_wall("back", np.array([[0.0, 0.0], [2e-3, 0.0], [1e-3, 1e-4]]), width=2e-3)


def test_plane_motion_keeps_spheres_in_their_plane():
    # Gravity pulls along z too; in plane motion the spheres neither fall along z nor
    # turn about x or y, and a velocity given along z is held at zero.
    w = two_spheres_on_a_floor()
    w.settings.gravity = (1.0, -9.81, 3.0)
    w.settings.planar = True
    w.prepare()
    w.velocity[0] = (0.0, 0.0, 0.05)
    x0, z0 = w.position[:, 0].copy(), w.position[:, 2].copy()
    w.run(2000)
    assert np.array_equal(w.position[:, 2], z0)
    assert np.all(w.velocity[:, 2] == 0.0)
    assert np.all(w.angular_velocity[:, :2] == 0.0)
    assert np.all(w.position[:, 0] > x0), "they still move in the plane"


def test_the_sphere_order_cells_are_a_setting_a_state_keeps(tmp_path):
    # Spheres on a line of 40 along x and 2 across z: in near-cube cells the curve
    # halves the line first (the lower half of x comes first), in the cells of the
    # box's proportions it halves the 2 across z first.
    def line_of_spheres(cells):
        w = sw.World()
        w.add_material(sw.Material())
        centres = np.array([[1.0e-3 * i, 0.0, 1.0e-3 * k] for i in range(40) for k in range(2)])
        w.add_spheres(centres, np.full(len(centres), 0.4e-3))
        w.settings.morton_cells = cells
        return w

    for cells, first_half in (("near_cubes", lambda x: x[:, 0] < 20e-3), ("box_proportions", lambda x: x[:, 2] == 0.0)):
        w = line_of_spheres(cells)
        assert w.settings.morton_cells == cells
        w.sort_spatially()
        assert np.all(first_half(w.position[:40])), cells
        w.save_state(str(tmp_path / "line.state"))
        loaded = line_of_spheres("near_cubes" if cells == "box_proportions" else "box_proportions")
        loaded.load_state(str(tmp_path / "line.state"))
        assert loaded.settings.morton_cells == cells
    with pytest.raises(sw.InputError, match="neither"):
        sw.World().settings.morton_cells = "cubes"
