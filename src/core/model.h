/* The modal model of the host structure: nodes, modes and one shape value per
 * node and mode for the chosen degree of freedom. Units are SI; frequencies are
 * stored in Hz. Shapes are stored together with their modal masses
 * M_j = phi_j' M phi_j (mass-normalised input has M_j = 1). */
#ifndef DVA_MODEL_H
#define DVA_MODEL_H

#include <stddef.h>

#include "err.h"
#include "frf.h"
#include "mesh.h"

typedef struct dva_node {
	long label;
	double x, y, z; /* m */
} dva_node;

typedef struct dva_model {
	size_t nn;         /* nodes */
	size_t nm;         /* modes */
	dva_node *nodes;   /* nn */
	double *freq;      /* nm, natural frequency, Hz */
	double *mass;      /* nm, modal mass M_j, kg */
	double *zeta;      /* nm, viscous modal damping ratio */
	double *phi;       /* nn * nm, node-major: phi[i * nm + j] is mode j at node i */
	size_t *by_label;  /* nn node indices sorted by label, for lookup */
	char dof;          /* the DOF the shapes belong to: 'x' 'y' 'z' translations, 'X' 'Y'
	                      'Z' rotations about x y z (rx ry rz; dva_dof_name) */
	int mass_assumed;  /* modal masses were missing: shapes taken as mass-normalised */
	char assumed[256]; /* what a reader had to assume besides the masses ("; "-separated,
	                      "" none): nodes at the origin, frequencies without a table... */
	char source[512];  /* where it came from: a file name or a built-in description */

	/* Residual (static) flexibility of the truncated modes among a few nodes,
	 * optional: nr nodes (indices into nodes) and an nr x nr symmetric matrix
	 * in m/N, row-major. Both solvers add it to the modal receptance. */
	size_t nr;
	size_t *resid_node;
	double *resid;
	/* Rayleigh damping of the truncated modes (C = beta K): their quasi-static
	 * part then behaves as resid / (1 + i w beta). 0: undamped residual. */
	double resid_beta;

	/* The mesh the nodes belong to, for drawing (mesh.h; empty when the
	 * source had none). Copied with the model, checked by dva_model_finish. */
	dva_mesh mesh;

	/* A measured-FRF model (load frf) instead of modes: nm is 0, the nodes
	 * are the measured points and the receptances come from this table on its
	 * own lines (frf.h). Owned; NULL for a modal model. */
	dva_frf *frf;

	int refs; /* owners in the session layer (snapshots share models); the core ignores it */
} dva_model;

/* A zeroed model with room for nn nodes and nm modes. */
dva_model *dva_model_new(size_t nn, size_t nm, dva_err *e);
void dva_model_free(dva_model *m);
dva_model *dva_model_copy(const dva_model *m, dva_err *e);

/* Checks every number (finite, f >= 0, M > 0, zeta >= 0, unique labels) and
 * builds the label index. f = 0 is a rigid-body mode. Call after filling a model by hand or from a
 * file. */
int dva_model_finish(dva_model *m, dva_err *e);

/* DOF codes: "x" "y" "z" "rx" "ry" "rz" <-> 'x' 'y' 'z' 'X' 'Y' 'Z'. */
const char *dva_dof_name(char dof);
/* 0 and the code in *dof, or -1 for an unknown name. */
int dva_dof_parse(const char *name, char *dof);
static inline int dva_dof_rotation(char dof)
{
	return dof == 'X' || dof == 'Y' || dof == 'Z';
}

/* Index of the node with this label, or -1. */
long dva_model_find(const dva_model *m, long label);
/* Index of the node nearest to (x, y, z); z is ignored when use_z is 0. */
size_t dva_model_nearest(const dva_model *m, double x, double y, double z, int use_z);
/* Index of the node where |phi_j| is largest (the first such node). */
size_t dva_model_antinode(const dva_model *m, size_t j);
/* max over nodes of |phi_j|. */
double dva_model_phimax(const dva_model *m, size_t j);
static inline double dva_model_phi(const dva_model *m, size_t node, size_t mode)
{
	return m->phi[node * m->nm + mode];
}

/* Rigid-body modes have freq 0 (readers map |f| below a threshold, and the
 * small negative eigenvalues FE solvers print for them, to 0). Their
 * receptance term is phi_j(x) phi_j(y) / (-w^2 M_j): the modal formula with
 * w_j = 0. They have no static flexibility and no absorber tunes to them. */
static inline int dva_model_rigid(const dva_model *m, size_t j)
{
	return m->freq[j] == 0;
}
size_t dva_model_nrigid(const dva_model *m);

/* Keeps only the modes whose flag is non-zero (keep has nm entries). */
int dva_model_keep_modes(dva_model *m, const unsigned char *keep, dva_err *e);
/* Adds the static flexibility sum_j phi_j(a) phi_j(b) / (M_j w_j^2) of the
 * modes flagged in fold to the residual (the mode-acceleration correction
 * for modes dropped above the band): into the model's residual at its
 * nodes, or, when it has none, into a new one at nodes[0..n). */
int dva_model_fold_static(dva_model *m, const unsigned char *fold, const size_t *nodes, size_t n,
                          dva_err *e);

/* Built-in models. */
dva_model *dva_model_sdof(double f_hz, double mass, double zeta, dva_err *e);

/* The same primary on a support (node 0) of mass msup, both free: a rigid
 * mode (0 Hz, shape 1 1, M = m + msup) and the elastic one (shape -m/msup at
 * the support, 1 at the mass; frequency and damping ratio sqrt(1 + m/msup)
 * times the grounded ones, from k and c = 2 zeta sqrt(k m)). With the
 * support's motion prescribed (motion input at node 0) the response is
 * H_10 / H_00 = (k + i w c) / (k + i w c - w^2 m) whatever msup: base
 * excitation. Under a force at node 1 it tends to the grounded primary as
 * msup grows. */
dva_model *dva_model_sdof_support(double f_hz, double mass, double zeta, double msup, dva_err *e);

typedef struct dva_plate_spec {
	double lx, ly;       /* m */
	double h;            /* thickness, m */
	double E, nu, rho;   /* Pa, -, kg/m^3 */
	double zeta;         /* modal damping ratio for every mode */
	size_t nx, ny;       /* grid of nodes, including the edges */
	size_t max_modes;    /* keep at most this many modes (0: no limit) */
	double fmax;         /* keep modes up to this frequency, Hz (0: no limit) */
	double support_mass; /* > 0: the edges on a free support of this mass, kg, node 0
	                        (dva_model_on_support); 0: simply supported on the ground */
} dva_plate_spec;

/* Simply supported Kirchhoff plate: w_mn = pi^2 (m^2/lx^2 + n^2/ly^2) sqrt(D/(rho h)),
 * D = E h^3 / (12 (1 - nu^2)), phi_mn = sin(m pi x/lx) sin(n pi y/ly),
 * M_mn = rho h lx ly / 4. Nodes are labelled 1.. row by row (x fastest); the
 * mesh is the grid's quads. At most DVA_PLATE_MAXVALS shape values (nodes
 * x modes, 800 MB of them). */
#define DVA_PLATE_MAXVALS 1e8
dva_model *dva_model_plate(const dva_plate_spec *s, dva_err *e);
/* rho h times the integral of phi_mn over the plate: the participation of
 * mode (m, n) in a rigid translation of its supports. */
double dva_plate_participation(const dva_plate_spec *s, size_t m, size_t n);

/* A fixed-base model put on a free support (a new node, label 0 or one above
 * the largest) of mass msup: the structure's modes q and the support's
 * translation y with M = [diag M_j, L; L', mtot + msup], K = diag(M_j w_j^2) + 0
 * (L_j the participation of mode j in a rigid motion of the supports, mtot the
 * structure's mass), solved again (LAPACK dsygv): J + 1 modes, one rigid,
 * mass-normalised. Undamped it is exact; the modal damping is carried as the
 * diagonal of diag(2 zeta_j w_j M_j) in the new modes, whose neglected coupling
 * is of the order mtot / msup. Prescribing the support's motion gives base
 * excitation. */
dva_model *dva_model_on_support(const dva_model *fixed, const double *L, double mtot, double msup,
                                dva_err *e);

#endif
