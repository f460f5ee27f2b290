"""Readers of LAMMPS dump custom / dump local text, on dumps written as LAMMPS writes them."""

from __future__ import annotations

import numpy as np
import pytest
from adpack.readers import (
    ContactColumns,
    DumpFormatError,
    atoms_universe,
    dump_universe,
    iter_atom_frames,
    iter_contact_frames,
    read_atom_frames,
    read_last_atom_frame,
)
from dump_text_writer import atoms_frame_text, local_frame_text, sphere_columns

LO, HI = [0.0, 0.0, 0.0], [2e-5, 2e-5, 8e-5]


def _deposition_dump(path, counts=(3, 5, 8), seed=0):
    """A dump whose atom count grows frame by frame, as during injection."""
    rng = np.random.default_rng(seed)
    text, frames = "", []
    for step, n in enumerate(counts):
        positions = rng.uniform(0, 2e-5, (n, 3))
        radii = rng.uniform(0.9e-6, 1.1e-6, n)
        text += atoms_frame_text(
            1000 * step, LO, HI, sphere_columns(positions, radii, {"c_coord": rng.integers(0, 4, n)})
        )
        frames.append((positions, radii))
    path.write_text(text)
    return frames


def test_atom_count_changes_between_frames(tmp_path):
    path = tmp_path / "deposit.dump"
    written = _deposition_dump(path)
    frames = read_atom_frames(path)
    assert [f.n_atoms for f in frames] == [3, 5, 8]
    assert [f.timestep for f in frames] == [0, 1000, 2000]
    for frame, (positions, radii) in zip(frames, written):
        assert frame.positions.dtype == np.float64
        np.testing.assert_array_equal(frame.positions, positions)  # %.17g round-trips float64 exactly
        np.testing.assert_array_equal(frame.radii, radii)
        assert frame.box.boundary == ("pp", "pp", "fm")
        assert "c_coord" in frame.columns and frame.columns["c_coord"].shape == (frame.n_atoms,)
    assert read_last_atom_frame(path).n_atoms == 8


def test_frames_are_read_lazily(tmp_path):
    path = tmp_path / "deposit.dump"
    _deposition_dump(path)
    with path.open() as handle:
        frames = iter_atom_frames(handle)
        first = next(frames)
        # only the first frame has been consumed: the file position is inside the file
        assert first.n_atoms == 3 and handle.tell() < path.stat().st_size
        assert [f.n_atoms for f in frames] == [5, 8]


def test_truncated_dump_names_file_and_line(tmp_path):
    path = tmp_path / "cut.dump"
    _deposition_dump(path)
    lines = path.read_text().splitlines(keepends=True)
    # keep 3 of the 8 atom rows of the last frame (its header is 9 lines long)
    header_last = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")][-1]
    first_atom_line = header_last + 9  # 0-based index of the first atom row of the last frame
    path.write_text("".join(lines[: first_atom_line + 3]))
    with pytest.raises(DumpFormatError) as error:
        read_atom_frames(path)
    message = str(error.value)
    assert str(path) in message and "truncated" in message
    assert error.value.line == first_atom_line + 4  # the first missing line, 1-based
    assert "3 of the 8" in message


def test_line_cut_in_the_middle_is_located(tmp_path):
    path = tmp_path / "cut.dump"
    _deposition_dump(path)
    text = path.read_text()
    path.write_text(text[: len(text) - 30])  # the last atom line loses its last columns
    with pytest.raises(DumpFormatError) as error:
        read_atom_frames(path)
    assert error.value.line == len(text[: len(text) - 30].splitlines())
    assert "columns" in str(error.value)


def test_malformed_number_and_header(tmp_path):
    path = tmp_path / "bad.dump"
    _deposition_dump(path, counts=(4,))
    lines = path.read_text().splitlines(keepends=True)
    lines[10] = lines[10].replace(lines[10].split()[3], "nan_x", 1)  # second atom row, the y column
    path.write_text("".join(lines))
    with pytest.raises(DumpFormatError, match=r"bad\.dump: line 11: not a number: 'nan_x'"):
        read_atom_frames(path)
    path.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\nten\n")
    with pytest.raises(DumpFormatError, match=r"line 4: expected an integer"):
        read_atom_frames(path)
    path.write_text("")
    with pytest.raises(DumpFormatError, match="empty dump"):
        read_atom_frames(path)
    with pytest.raises(FileNotFoundError, match="missing.dump"):
        read_atom_frames(tmp_path / "missing.dump")


@pytest.mark.parametrize("token", ["nan", "-nan", "inf", "-inf"])
def test_a_non_finite_value_in_any_atom_column_names_file_line_and_column(tmp_path, token):
    # LAMMPS writes a diverged coordinate as nan or inf; such a value must never reach the analysis (scipy's
    # periodic cKDTree aborts on it, or the frame gives a plausible wrong answer)
    path = tmp_path / "diverged.dump"
    _deposition_dump(path, counts=(3, 5))
    lines = path.read_text().splitlines(keepends=True)
    row = len(lines) - 2  # 0-based: the fourth of the five atom rows of the last frame
    tokens = lines[row].split()
    tokens[3] = token  # the y column (id type x y ...)
    lines[row] = " ".join(tokens) + "\n"
    path.write_text("".join(lines))
    with pytest.raises(DumpFormatError) as error:
        read_atom_frames(path)
    assert error.value.line == row + 1
    assert str(error.value) == f"{path}: line {row + 1}: column 4 (y) is not finite: {token}"


def test_a_non_finite_contact_force_names_file_line_and_column(tmp_path):
    path = tmp_path / "contacts.dump"
    columns = {
        "c_ids[1]": np.array([1, 2, 3]),
        "c_ids[2]": np.array([2, 3, 4]),
        **{f"c_pf[{k}]": np.array([1e-7, 2e-7, 3e-7]) for k in range(1, 8)},
    }
    columns["c_pf[7]"] = np.array([1.0, 1.0, 2.0])
    columns["c_pf[2]"] = np.array([1e-8, np.inf, 1e-8])
    path.write_text(local_frame_text(100, LO, HI, columns))
    with pytest.raises(DumpFormatError) as error:
        list(iter_contact_frames(path))
    assert str(error.value) == f"{path}: line 11: column 4 (c_pf[2]) is not finite: inf"


def test_missing_radius_column_is_named(tmp_path):
    path = tmp_path / "noradius.dump"
    columns = sphere_columns(np.zeros((2, 3)), np.ones(2))
    del columns["radius"]
    path.write_text(atoms_frame_text(0, LO, HI, columns))
    with pytest.raises(DumpFormatError, match="radius"):
        read_atom_frames(path)


def test_scaled_positions_and_diameter(tmp_path):
    path = tmp_path / "scaled.dump"
    positions = np.array([[0.25, 0.5, 0.125], [0.75, 0.5, 0.5]])
    columns = {
        "id": np.array([1, 2]),
        "type": np.array([1, 1]),
        "xs": positions[:, 0],
        "ys": positions[:, 1],
        "zs": positions[:, 2],
        "diameter": np.array([2e-6, 3e-6]),
    }
    path.write_text(atoms_frame_text(7, LO, HI, columns))
    frame = read_last_atom_frame(path)
    np.testing.assert_allclose(frame.positions, positions * np.array(HI))
    np.testing.assert_allclose(frame.radii, [1e-6, 1.5e-6])


def _contact_table(n=6):
    return {
        "c_ids[1]": np.arange(1, n + 1),
        "c_ids[2]": np.arange(2, n + 2),
        **{f"c_pf[{k}]": np.full(n, float(k)) for k in range(1, 7)},
        "c_pf[7]": np.array([0, 1, 2, 1, 2, 0][:n]),
    }


def test_contact_columns_by_position(tmp_path):
    path = tmp_path / "contacts.dump"
    path.write_text(local_frame_text(100, LO, HI, _contact_table()))
    (frame,) = list(iter_contact_frames(path))
    np.testing.assert_array_equal(frame.id_i, np.arange(1, 7))
    np.testing.assert_array_equal(frame.id_j, np.arange(2, 8))
    # p1..p7 in order: the k-th quantity holds the value k
    for k, name in enumerate(
        ("normal_force", "tangential_force", "rolling_torque", "twisting_torque", "contact_radius", "overlap"), start=1
    ):
        assert frame.quantities[name][0] == k
    np.testing.assert_array_equal(frame.alive(), [False, True, True, True, True, False])


def test_contact_columns_with_index_column_and_explicit_map(tmp_path):
    table = _contact_table()
    with_index = {"index": np.arange(1, 7), **table}
    path = tmp_path / "contacts.dump"
    path.write_text(local_frame_text(100, LO, HI, with_index))
    (frame,) = list(iter_contact_frames(path))
    np.testing.assert_array_equal(frame.id_i, np.arange(1, 7))
    assert frame.quantities["state"][2] == 2
    # an explicit map: swap the meaning of two columns
    mapping = ContactColumns.from_mapping(
        {"id_i": "c_ids[1]", "id_j": "c_ids[2]", "normal_force": "c_pf[2]", "state": 9}
    )
    (frame,) = list(iter_contact_frames(path, mapping))
    assert frame.quantities["normal_force"][0] == 2.0
    assert set(frame.quantities) == {"normal_force", "state"}
    with pytest.raises(DumpFormatError, match="c_missing"):
        list(iter_contact_frames(path, ContactColumns(id_i="c_missing", id_j="c_ids[2]")))
    with pytest.raises(ValueError, match="unknown contact quantity 'force'"):
        ContactColumns.from_mapping({"force": "c_pf[1]"})


def test_contact_state_out_of_range_is_reported(tmp_path):
    table = _contact_table()
    table["c_pf[7]"] = np.array([0, 1, 7, 1, 2, 0])
    path = tmp_path / "contacts.dump"
    path.write_text(local_frame_text(100, LO, HI, table))
    with pytest.raises(DumpFormatError, match="state must be 0, 1 or 2; row 3 has 7"):
        list(iter_contact_frames(path))


@pytest.mark.filterwarnings("ignore:Guessed all Masses", "ignore:Reader has no dt")
def test_universe_from_fixed_n_frames(tmp_path):
    path = tmp_path / "fixed.dump"
    rng = np.random.default_rng(3)
    text = ""
    trajectory = []
    for step in range(3):
        positions = rng.uniform(1e-6, 1.9e-5, (4, 3))
        trajectory.append(positions)
        columns = sphere_columns(positions, np.full(4, 1e-6))
        order = [2, 0, 3, 1]  # LAMMPS writes atoms in any order: the universe sorts by id
        text += atoms_frame_text(step, LO, HI, {k: np.asarray(v)[order] for k, v in columns.items()})
    path.write_text(text)
    universe = atoms_universe(read_atom_frames(path))
    assert universe.trajectory.n_frames == 3
    np.testing.assert_array_equal(universe.atoms.ids, [1, 2, 3, 4])
    np.testing.assert_allclose(universe.atoms.radii, 1e-6)
    for ts, positions in zip(universe.trajectory, trajectory):
        np.testing.assert_allclose(universe.atoms.positions, positions, rtol=1e-6)
        np.testing.assert_allclose(ts.dimensions[:3], HI, rtol=1e-6)
    mda_universe = dump_universe(path)  # MDAnalysis' own LAMMPS DUMP reader on the same text
    assert mda_universe.trajectory.n_frames == 3 and len(mda_universe.atoms) == 4


def test_universe_refuses_changing_atom_count(tmp_path):
    path = tmp_path / "deposit.dump"
    _deposition_dump(path)
    with pytest.raises(ValueError, match="fixed N"):
        atoms_universe(read_atom_frames(path))


def _deck_table(n=4):
    """The deposition deck's contact columns: ids, dist dx dy dz, p1..p7."""
    geometry = {"dist": np.full(n, 2e-6), "dx": np.full(n, 1e-6), "dy": np.zeros(n), "dz": np.full(n, -1e-6)}
    values = {
        name: np.full(n, float(k)) for k, name in enumerate(("fn", "ft", "m_roll", "m_twist", "a", "delta"), start=1)
    }
    return {
        "id1": np.arange(1, n + 1),
        "id2": np.arange(2, n + 2),
        **geometry,
        **values,
        "state": np.array([1, 2, 0, 1][:n]),
    }


@pytest.mark.parametrize("named", [True, False])
def test_contact_columns_of_the_deposition_deck(tmp_path, named):
    table = _deck_table()
    if not named:  # without dump_modify colname LAMMPS writes c_ID[k] names
        generic = ["c_pair_ids[1]", "c_pair_ids[2]"] + [f"c_pairs[{k}]" for k in range(1, 12)]
        table = dict(zip(generic, table.values()))
    path = tmp_path / "final_contacts.dump"
    path.write_text(local_frame_text(100, LO, HI, table))
    (frame,) = list(iter_contact_frames(path))
    np.testing.assert_array_equal(frame.id_j, [2, 3, 4, 5])
    for k, name in enumerate(
        ("normal_force", "tangential_force", "rolling_torque", "twisting_torque", "contact_radius", "overlap"), start=1
    ):
        assert frame.quantities[name][0] == k, name
    np.testing.assert_array_equal(frame.alive(), [True, True, False, True])
