"""gelnet.Network: the lattice by hand, views without copies, the same
network as gelnet run builds, bit for bit."""

import math
import os

import h5py
import numpy as np
import pytest

import gelnet


def test_three_by_two_lattice_by_hand():
    net = gelnet.Network(lx=3, ly=2)
    assert (net.lx, net.ly) == (3, 2)
    assert net.num_nodes == 6
    # Lx (3 Ly - 2): 3 in-row springs per row and 2 Lx between the rows.
    assert net.num_springs == 3 * (3 * 2 - 2) == 12
    assert net.num_free_nodes == 3
    assert net.vacancies == 0 and net.discarded_nodes == 0
    h = math.sqrt(3) / 2
    expected = np.array([[0, 0], [1, 0], [2, 0], [0.5, h], [1.5, h], [2.5, h]])
    np.testing.assert_array_equal(net.reference_positions, expected)
    np.testing.assert_array_equal(net.lattice_index,
                                  [[0, 0], [1, 0], [2, 0], [0, 1], [1, 1], [2, 1]])
    np.testing.assert_array_equal(net.node_site, np.arange(6))
    np.testing.assert_array_equal(net.fixed, [True, True, True, False, False, False])
    # Canonical bond order (network/lattice.h): per site the in-row bond to
    # the right, then (row 0, even) up-right (i, 1) and up-left (i-1, 1).
    np.testing.assert_array_equal(net.springs, [
        [0, 1], [0, 3], [0, 5],
        [1, 2], [1, 4], [1, 3],
        [2, 0], [2, 5], [2, 4],
        [3, 4], [4, 5], [5, 3]])
    np.testing.assert_array_equal(net.image_shift, [0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    np.testing.assert_array_equal(net.direction, [0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 0, 0])
    np.testing.assert_array_equal(net.stiffness, 1.0 / net.rest_length)
    assert (net.rest_length > 0).all()
    # At the reference configuration the energy is sum k/2 (1 - l0)^2.
    expected_energy = np.sum(0.5 * net.stiffness * (1.0 - net.rest_length) ** 2)
    assert net.energy() == pytest.approx(expected_energy, rel=1e-14)
    e, g = net.energy(gradient=True)
    assert g.shape == (6, 2) and (g[:3] == 0).all()
    assert net.max_force() == np.max(np.abs(g[3:]))


def test_arrays_are_read_only_views_of_the_network():
    net = gelnet.Network(lx=8, ly=6, vacancy_concentration=0.2, seed=5)
    for name in ("node_site", "fixed", "spring_a", "spring_b", "image_shift", "direction",
                 "rest_length", "stiffness"):
        a, b = getattr(net, name), getattr(net, name)
        assert not a.flags.writeable, name
        assert a.base is not None, name
        # Two accesses share the network's memory: no copy.
        assert np.shares_memory(a, b), name
        with pytest.raises(ValueError):
            a[0] = a[0]
    rest = net.rest_length
    del net  # the view keeps the network alive
    assert np.isfinite(rest).all() and rest.dtype == np.float64


def test_vacancies_and_discarded_sites_partition_the_lattice():
    net = gelnet.Network(lx=16, ly=12, vacancy_concentration=0.4, seed=9)
    vacant, discarded = net.vacancy_sites, net.discarded_sites
    assert len(vacant) == net.vacancies == round(0.4 * 16 * 12)
    assert len(discarded) == net.discarded_nodes
    sites = np.concatenate([net.node_site, vacant, discarded])
    np.testing.assert_array_equal(np.sort(sites), np.arange(16 * 12))


def test_same_seed_same_network_as_gelnet_run(cli_run):
    # Realisation r at concentration c of the regression experiment (seed
    # 2002): the network gelnet run stored, array for array.
    for c, r in [(0.0, 0), (0.3, 1)]:
        net = gelnet.Network(lx=32, ly=24, seed=2002, vacancy_concentration=c, realization=r)
        path = os.path.join(cli_run, f"c{c:.3f}", f"r{r:03d}", "network.h5")
        with h5py.File(path, "r") as f:
            assert f.attrs["seed"] == net.seed
            np.testing.assert_array_equal(f["/nodes/reference_position"][()],
                                          net.reference_positions)
            np.testing.assert_array_equal(f["/nodes/fixed"][()], net.fixed.astype(np.uint8))
            np.testing.assert_array_equal(f["/nodes/lattice_index"][()], net.lattice_index)
            np.testing.assert_array_equal(f["/springs/nodes"][()], net.springs)
            np.testing.assert_array_equal(f["/springs/image_shift"][()], net.image_shift)
            np.testing.assert_array_equal(f["/springs/rest_length"][()], net.rest_length)
            np.testing.assert_array_equal(f["/springs/stiffness"][()], net.stiffness)
            assert f.attrs["vacancies"] == net.vacancies
            assert f.attrs["discarded_nodes"] == net.discarded_nodes
        # The network's own seed (summary.yaml's seed) builds it too.
        again = gelnet.Network(lx=32, ly=24, vacancy_concentration=c, network_seed=net.seed)
        np.testing.assert_array_equal(again.rest_length, net.rest_length)
        assert gelnet.config({"seed": 2002}).realization_seed(c, r) == net.seed


def test_read_network_gives_the_same_network(cli_run):
    path = os.path.join(cli_run, "c0.300", "r000", "network.h5")
    stored, u = gelnet.read_network(path)
    built = gelnet.Network(lx=32, ly=24, seed=2002, vacancy_concentration=0.3)
    for name in ("node_site", "springs", "image_shift", "rest_length", "stiffness", "fixed"):
        np.testing.assert_array_equal(getattr(stored, name), getattr(built, name))
    assert u.shape == (stored.num_nodes, 2)
    with h5py.File(path, "r") as f:
        np.testing.assert_array_equal(stored.positions(u), f["/nodes/position"][()])


def test_periodic_bulk_and_gravity():
    net = gelnet.Network(lx=8, ly=6, periodic_y=True, gravity=0.01, seed=3)
    assert net.periodic_y and net.gravity == 0.01
    assert net.num_springs == 3 * 8 * 6
    assert net.fixed.sum() == 1
    assert set(np.unique(net.image_shift_y)) <= {0, 1}
