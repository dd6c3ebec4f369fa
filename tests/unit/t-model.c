/* The modal model: validation, label lookup, nearest node, antinode, mode
 * selection, copies, the built-in 1-DOF, and the simply supported plate
 * against its closed form. Absorber derived quantities and validation. The
 * drawing mesh: edges counted by hand for single elements, shared faces and
 * grids (Euler's count for a grid), copies, checks and the plate's quads. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/absorber.h"
#include "core/model.h"
#include "tap.h"

static dva_model *small_model(void)
{
	dva_err e;
	dva_model *m = dva_model_new(4, 2, &e);
	long labels[] = {40, 7, 19, 3};
	for (size_t i = 0; i < 4; i++) {
		m->nodes[i].label = labels[i];
		m->nodes[i].x = (double)i;
		m->nodes[i].y = 0.5 * (double)i;
		m->nodes[i].z = i == 2 ? 5 : 0;
		m->phi[i * 2 + 0] = 0.1 * (double)(i + 1);
		m->phi[i * 2 + 1] = i == 1 ? -0.9 : 0.2;
	}
	m->freq[0] = 5;
	m->freq[1] = 12;
	m->mass[0] = m->mass[1] = 1;
	m->zeta[0] = 0.01;
	return m;
}

static void test_validation(void)
{
	dva_err e;
	struct {
		const char *what, *expect;
		void (*spoil)(dva_model *);
	} cases[] = {
	    {"negative frequency", "frequency", NULL},
	    {"negative modal mass", "modal mass", NULL},
	    {"NaN damping", "damping", NULL},
	    {"negative damping", "damping", NULL},
	    {"infinite shape value", "shape", NULL},
	    {"duplicate label", "duplicate node label 7", NULL},
	    {"NaN coordinate", "coordinates", NULL},
	    {"bad DOF", "DOF", NULL},
	};
	for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
		dva_model *m = small_model();
		switch (c) {
		case 0:
			m->freq[1] = -1e-9; /* readers map small negative ones to 0 */
			break;
		case 1:
			m->mass[0] = -2;
			break;
		case 2:
			m->zeta[1] = NAN;
			break;
		case 3:
			m->zeta[0] = -0.1;
			break;
		case 4:
			m->phi[5] = INFINITY;
			break;
		case 5:
			m->nodes[3].label = 7;
			break;
		case 6:
			m->nodes[2].y = NAN;
			break;
		case 7:
			m->dof = 'q';
			break;
		}
		e.msg[0] = 0;
		int rc = dva_model_finish(m, &e);
		ok(rc == -1 && strstr(e.msg, cases[c].expect), "%s rejected: %s", cases[c].what,
		   e.msg);
		dva_model_free(m);
	}
	dva_model *m = small_model();
	ok(dva_model_finish(m, &e) == 0, "good model accepted");
	dva_model_free(m);
	ok(dva_model_new(0, 3, &e) == NULL, "model without nodes refused: %s", e.msg);
	m = dva_model_new(2, 0, &e);
	ok(m && dva_model_finish(m, &e) == -1 && strstr(e.msg, "no modes"),
	   "model without modes refused: %s", e.msg);
	dva_model_free(m);
}

static void test_lookup(void)
{
	dva_err e;
	dva_model *m = small_model();
	dva_model_finish(m, &e);
	ok(dva_model_find(m, 40) == 0 && dva_model_find(m, 7) == 1 && dva_model_find(m, 19) == 2 &&
	       dva_model_find(m, 3) == 3,
	   "find by label");
	ok(dva_model_find(m, 8) == -1 && dva_model_find(m, -5) == -1 && dva_model_find(m, 41) == -1,
	   "missing labels give -1");
	ok(dva_model_nearest(m, 2.1, 1.0, 0, 0) == 2, "nearest ignoring z");
	ok(dva_model_nearest(m, 2.1, 1.0, 0, 1) == 1 || dva_model_nearest(m, 2.1, 1.0, 0, 1) == 3,
	   "nearest with z avoids the raised node");
	ok(dva_model_antinode(m, 0) == 3 && fabs(dva_model_phimax(m, 0) - 0.4) < 1e-15,
	   "antinode of mode 1");
	ok(dva_model_antinode(m, 1) == 1 && fabs(dva_model_phimax(m, 1) - 0.9) < 1e-15,
	   "antinode of mode 2 by |phi| (negative value)");
	dva_model *c = dva_model_copy(m, &e);
	ok(c && c->nn == 4 && c->nm == 2 && dva_model_find(c, 19) == 2 && c->phi[3] == m->phi[3] &&
	       c->phi != m->phi,
	   "deep copy");
	unsigned char keep[2] = {0, 1};
	ok(dva_model_keep_modes(c, keep, &e) == 0 && c->nm == 1 && c->freq[0] == 12 &&
	       c->phi[1] == -0.9 && c->phi[3] == 0.2,
	   "keep modes compacts frequencies and shapes");
	unsigned char none[1] = {0};
	ok(dva_model_keep_modes(c, none, &e) == -1, "keeping no mode refused: %s", e.msg);
	dva_model_free(c);
	dva_model_free(m);
}

static void test_sdof(void)
{
	dva_err e;
	dva_model *m = dva_model_sdof(12.5, 830, 0.02, &e);
	ok(m && m->nn == 1 && m->nm == 1 && m->nodes[0].label == 1 && m->phi[0] == 1 &&
	       m->mass[0] == 830 && m->freq[0] == 12.5 && m->zeta[0] == 0.02 &&
	       dva_model_find(m, 1) == 0,
	   "sdof model: one node labelled 1, phi 1, modal mass M");
	dva_model_free(m);
	ok(dva_model_sdof(0, 1, 0, &e) == NULL && strstr(e.msg, "freq"), "sdof freq 0 refused: %s",
	   e.msg);
	ok(dva_model_sdof(1, -1, 0, &e) == NULL && strstr(e.msg, "mass"),
	   "sdof negative mass refused: %s", e.msg);
}

/* Frequencies of a simply supported plate, computed independently here:
 * every (m, n), sorted. */
static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static void test_plate(void)
{
	dva_err e;
	dva_plate_spec s = {.lx = 2,
	                    .ly = 1.2,
	                    .h = 0.01,
	                    .E = 70e9,
	                    .nu = 0.3,
	                    .rho = 2700,
	                    .zeta = 0.02,
	                    .nx = 21,
	                    .ny = 13,
	                    .max_modes = 30};
	dva_model *m = dva_model_plate(&s, &e);
	if (!ok(m != NULL, "plate built %s", m ? "" : e.msg))
		return;
	double D = s.E * pow(s.h, 3) / (12 * (1 - s.nu * s.nu));
	double want[900];
	size_t n = 0;
	for (int a = 1; a <= 30; a++)
		for (int b = 1; b <= 30; b++)
			want[n++] = M_PI / 2 * (a * a / (s.lx * s.lx) + b * b / (s.ly * s.ly)) *
			            sqrt(D / (s.rho * s.h));
	qsort(want, n, sizeof *want, cmp_double);
	double worst = 0;
	for (size_t j = 0; j < 30; j++) {
		double d = fabs(m->freq[j] / want[j] - 1);
		worst = d > worst ? d : worst;
	}
	ok(m->nm == 30 && worst < 1e-13,
	   "plate: 30 frequencies match f = (pi/2)(m^2/lx^2+n^2/ly^2) sqrt(D/rho h) (%.1e)", worst);
	ok(fabs(m->freq[0] - 0.5 * M_PI * (1 / 4.0 + 1 / 1.44) * sqrt(D / (s.rho * s.h))) < 1e-9,
	   "plate fundamental %.4f Hz", m->freq[0]);
	int sorted = 1;
	for (size_t j = 1; j < m->nm; j++)
		sorted &= m->freq[j] >= m->freq[j - 1];
	ok(sorted, "plate modes sorted by frequency");
	ok(m->nn == 21 * 13 && m->nodes[0].x == 0 && m->nodes[20].x == 2 &&
	       fabs(m->nodes[21].y - 0.1) < 1e-15 && m->nodes[21 * 13 - 1].y == 1.2 &&
	       m->nodes[22].label == 23,
	   "plate nodes on a grid including the edges, labelled row by row");
	ok(fabs(m->mass[0] - s.rho * s.h * s.lx * s.ly / 4) < 1e-12,
	   "plate modal mass rho h lx ly / 4");
	/* first mode: sin(pi x/lx) sin(pi y/ly): 1 at the centre, 0 on the edges */
	size_t centre = 6 * 21 + 10;
	ok(fabs(dva_model_phi(m, centre, 0) - 1) < 1e-15 && dva_model_phi(m, 5, 0) == 0 &&
	       dva_model_antinode(m, 0) == centre,
	   "plate first shape: 1 at the centre, exactly 0 on the edge");
	/* mode (2,1) has an exact nodal line through the centre */
	size_t j21 = 0;
	for (size_t j = 0; j < m->nm; j++)
		if (fabs(m->freq[j] /
		             (0.5 * M_PI * (4 / 4.0 + 1 / 1.44) * sqrt(D / (s.rho * s.h))) -
		         1) < 1e-12)
			j21 = j;
	ok(j21 > 0 && dva_model_phi(m, centre, j21) == 0,
	   "plate mode (2,1): exact zero on its nodal line");
	/* orthogonality on the grid (a check on the shapes): sum phi_1 phi_(2,1) = 0 */
	double dot = 0;
	for (size_t i = 0; i < m->nn; i++)
		dot += dva_model_phi(m, i, 0) * dva_model_phi(m, i, j21);
	ok(fabs(dot) < 1e-12, "plate shapes orthogonal on the grid (%.1e)", dot);
	dva_model_free(m);
	s.max_modes = 0;
	s.fmax = 200;
	m = dva_model_plate(&s, &e);
	size_t count = 0;
	for (size_t k = 0; k < n; k++)
		count += want[k] <= 200;
	ok(m && m->nm == count && m->freq[m->nm - 1] <= 200, "plate modes up to 200 Hz: %zu",
	   m ? m->nm : 0);
	dva_model_free(m);
	/* the first K modes of any aspect ratio: those of every index pair up to
	 * (K, K), sorted (the builder lists only the pairs below a bound) */
	const size_t ks[] = {1, 2, 7, 50, 333};
	const double lys[] = {1.2, 0.02, 2, 150};
	int same = 1;
	for (size_t q = 0; q < sizeof ks / sizeof *ks; q++)
		for (size_t r = 0; r < sizeof lys / sizeof *lys; r++) {
			dva_plate_spec t = s;
			t.nx = t.ny = 2, t.fmax = 0, t.max_modes = ks[q], t.ly = lys[r];
			size_t K = ks[q], nall = 0;
			double *all = malloc(K * K * sizeof *all);
			for (size_t a = 1; a <= K; a++)
				for (size_t b = 1; b <= K; b++)
					all[nall++] = M_PI / 2 *
					              ((double)(a * a) / (t.lx * t.lx) +
					               (double)(b * b) / (t.ly * t.ly)) *
					              sqrt(D / (t.rho * t.h));
			qsort(all, nall, sizeof *all, cmp_double);
			dva_model *p = dva_model_plate(&t, &e);
			same &= p && p->nm == K;
			for (size_t j = 0; p && j < p->nm && j < K; j++)
				same &= fabs(p->freq[j] / all[j] - 1) < 1e-13;
			if (!same)
				diag("K %zu ly %g: differs", K, t.ly);
			dva_model_free(p);
			free(all);
		}
	ok(same, "plate: the first K modes equal the sorted K x K index pairs' (K 1..333, ly/lx "
	         "0.01..75)");
	dva_plate_spec big = s;
	big.nx = big.ny = 2000, big.fmax = 0, big.max_modes = 100000;
	ok(dva_model_plate(&big, &e) == NULL && strstr(e.msg, "more than 100000000 shape values"),
	   "plate of 2000 x 2000 nodes x 100000 modes refused by its size: %s", e.msg);
	s.nx = 1;
	ok(dva_model_plate(&s, &e) == NULL, "plate with 1 node across refused: %s", e.msg);
	s.nx = 5;
	s.nu = 0.6;
	ok(dva_model_plate(&s, &e) == NULL, "plate with nu 0.6 refused: %s", e.msg);
}

static void test_absorber(void)
{
	dva_err e;
	dva_model *m = small_model();
	dva_model_finish(m, &e);
	dva_absorber a = {.name = "A1", .node = 1, .m = 2, .on = 1, .mode = -1};
	dva_absorber_set_tuning(&a, 10, 0.05);
	ok(fabs(dva_absorber_freq(&a) - 10) < 1e-12 && fabs(dva_absorber_zeta(&a) - 0.05) < 1e-14,
	   "absorber tuning round trip f_a, zeta_a");
	ok(fabs(a.c - 2 * 0.05 * 2 * 2 * M_PI * 10) < 1e-9,
	   "zeta relative to the absorber's own frequency");
	ok(dva_absorber_check(&a, m, &e) == 0, "good absorber accepted");
	double mu = dva_mass_to_mu(m, 1, 0.5);
	ok(fabs(mu - 0.5 * 0.81) < 1e-14 && fabs(dva_mu_to_mass(m, 1, mu) - 0.5) < 1e-14,
	   "mu uses the shape scaled to max |phi| = 1");
	ok(fabs(dva_effective_mass(m, 0, 1) - 1 / 0.04) < 1e-12, "effective modal mass M / phi^2");
	m->phi[2 * 2 + 1] = 0;
	ok(isinf(dva_effective_mass(m, 1, 2)), "effective modal mass on a nodal line is infinite");
	dva_absorber b = a;
	b.node = 9;
	ok(dva_absorber_check(&b, m, &e) == -1 && strstr(e.msg, "A1"), "absorber off the model: %s",
	   e.msg);
	b = a;
	b.k = 0;
	ok(dva_absorber_check(&b, m, &e) == -1, "absorber with k 0: %s", e.msg);
	b = a;
	b.m = NAN;
	ok(dva_absorber_check(&b, m, &e) == -1 && strstr(e.msg, "mass"),
	   "absorber with NaN mass: %s", e.msg);
	b = a;
	b.mode = 2;
	ok(dva_absorber_check(&b, m, &e) == -1, "absorber targeting a missing mode: %s", e.msg);
	dva_model_free(m);
}

/* an element of kind k over nodes 0.. of a model with nn nodes */
static void one_el(dva_mesh *ms, int kind, const size_t *nodes, size_t nel)
{
	size_t c = (size_t)dva_el_corners(kind);
	ms->el_kind = malloc(nel);
	ms->el_node = malloc(nel * c * sizeof *ms->el_node);
	for (size_t i = 0; i < nel; i++)
		ms->el_kind[i] = (unsigned char)kind;
	memcpy(ms->el_node, nodes, nel * c * sizeof *nodes);
	ms->nel = nel;
}

static size_t nedges(const dva_mesh *ms)
{
	size_t *p = NULL, n = 0;
	dva_err e;
	if (dva_mesh_edges(ms, &p, &n, &e))
		return (size_t)-1;
	free(p);
	return n;
}

static void test_mesh(void)
{
	dva_err e;
	/* a cube's 12 edges, a tetrahedron's 6, a wedge's 9, a pyramid's 8 */
	static const size_t hex[] = {0, 1, 2, 3, 4, 5, 6, 7};
	static const int kinds[] = {DVA_EL_HEX,  DVA_EL_TET, DVA_EL_WEDGE, DVA_EL_PYRAMID,
	                            DVA_EL_QUAD, DVA_EL_TRI, DVA_EL_LINE};
	static const size_t want[] = {12, 6, 9, 8, 4, 3, 1};
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		dva_mesh ms = {0};
		one_el(&ms, kinds[k], hex, 1);
		ok(nedges(&ms) == want[k], "one %s: %zu edges (got %zu)", dva_el_name(kinds[k]),
		   want[k], nedges(&ms));
		dva_mesh_free(&ms);
	}
	/* two tetrahedra sharing the face 1 2 3: 6 + 6 - 3 */
	static const size_t two[] = {0, 1, 2, 3, 4, 1, 2, 3};
	dva_mesh ms = {0};
	one_el(&ms, DVA_EL_TET, two, 2);
	ok(nedges(&ms) == 9, "two tetrahedra on one face: 9 edges (got %zu)", nedges(&ms));
	ok(dva_mesh_check(&ms, 5, &e) == 0 && dva_mesh_check(&ms, 4, &e) == -1 &&
	       strstr(e.msg, "node index 4 of 4"),
	   "check: an index past the nodes refused (%s)", e.msg);
	dva_mesh cp;
	ok(dva_mesh_copy(&cp, &ms, &e) == 0 && cp.nel == 2 &&
	       !memcmp(cp.el_node, ms.el_node, sizeof two) && cp.el_node != ms.el_node,
	   "copy: the same connectivity in its own arrays");
	dva_mesh_free(&cp);
	/* a trace line 0-1-2, a lift, 4: along the tetrahedra's edges, no new one */
	ms.tr_start = malloc(2 * sizeof *ms.tr_start);
	ms.tr_node = malloc(5 * sizeof *ms.tr_node);
	size_t tr[] = {0, 1, 2, DVA_MESH_LIFT, 4};
	memcpy(ms.tr_node, tr, sizeof tr);
	ms.tr_start[0] = 0, ms.tr_start[1] = 5, ms.ntr = 1;
	ok(nedges(&ms) == 9, "a trace line along existing edges, with a lift: 9 edges (got %zu)",
	   nedges(&ms));
	ms.tr_node[3] = 0; /* 0-1-2-0-4: 0-4 is new */
	ok(nedges(&ms) == 10, "the lift replaced by node 0: 0-4 added, 10 edges (got %zu)",
	   nedges(&ms));
	dva_mesh_free(&ms);
	/* a grid of nx by ny nodes has (nx - 1) ny + nx (ny - 1) edges */
	for (size_t nx = 2; nx < 7; nx += 2)
		for (size_t ny = 2; ny < 6; ny++) {
			ok(dva_mesh_grid(&ms, nx, ny, &e) == 0 && ms.nel == (nx - 1) * (ny - 1) &&
			       nedges(&ms) == (nx - 1) * ny + nx * (ny - 1),
			   "grid %zu x %zu: %zu quads, %zu edges", nx, ny, (nx - 1) * (ny - 1),
			   (nx - 1) * ny + nx * (ny - 1));
			dva_mesh_free(&ms);
		}
	/* the plate carries its grid; a copy and the model on a support keep it */
	dva_plate_spec s = {.lx = 1,
	                    .ly = 0.6,
	                    .h = 0.005,
	                    .E = 70e9,
	                    .nu = 0.3,
	                    .rho = 2700,
	                    .zeta = 0.01,
	                    .nx = 7,
	                    .ny = 5,
	                    .max_modes = 4};
	dva_model *m = dva_model_plate(&s, &e);
	ok(m && m->mesh.nel == 24 && nedges(&m->mesh) == 58 && m->mesh.el_node[4 + 2] == 9,
	   "plate 7 x 5: 24 quads, 58 edges; the second quad is nodes 2 3 10 9 (indices 1 2 9 8)");
	dva_model *c = m ? dva_model_copy(m, &e) : NULL;
	ok(c && c->mesh.nel == 24 && !memcmp(c->mesh.el_node, m->mesh.el_node, 96 * sizeof(size_t)),
	   "model copy keeps the mesh");
	dva_model_free(c);
	s.support_mass = 100;
	dva_model *sm = dva_model_plate(&s, &e);
	ok(sm && sm->nn == 36 && sm->mesh.nel == 24 && dva_model_finish(sm, &e) == 0,
	   "plate on a support: the mesh stays on the plate's 35 nodes");
	dva_model_free(sm);
	/* a bad index in a model's mesh fails its finish */
	if (m) {
		m->mesh.el_node[0] = 35;
		ok(dva_model_finish(m, &e) == -1 && strstr(e.msg, "mesh element 1"),
		   "finish refuses a mesh node past the model's (%s)", e.msg);
	}
	dva_model_free(m);
}

int main(void)
{
	test_validation();
	test_lookup();
	test_sdof();
	test_plate();
	test_absorber();
	test_mesh();
	return done_testing();
}
