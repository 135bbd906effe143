/* Soundings and wind profiles (host/system/sounding.c, docs/wind.md): the
 * two formats read to the values by hand, interpolated as the docs say (T
 * and the wind's components linear in altitude, ln p linear), the shipped
 * examples equal to each other and to the standard atmosphere within their
 * rounding, and every malformed file refused with file:line and why.
 *
 * usage: test_sounding REPO_ROOT */
#include "check.h"

#include "chuteperf/physics.h"
#include "system/sounding.h"
#include "system/units.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#define KT (1852.0 / 3600.0)
#define R_AIR CHUTE_GAS_CONSTANT_AIR

static units *u;
static char dir[] = "/tmp/chuteperf-sounding-XXXXXX";

static const char *write_file(const char *name, const char *body)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    fputs(body, f);
    fclose(f);
    return path;
}

#define W_HEAD                                                                          \
    "<H2>12345 TEST Observations at 00Z 01 Jan 2026</H2>\n<PRE>\n"                      \
    "-----------------------------------------------------------------------------\n"   \
    "   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV\n"   \
    "    hPa     m      C      C      %    g/kg    deg   knot     K      K      K \n"   \
    "-----------------------------------------------------------------------------\n"

static void wyoming_values(void)
{
    char err[512];
    const char *p = write_file("w.txt", W_HEAD
        " 1000.0     50                                                               \n"
        "  950.0    500   10.0    5.0     70   5.00    270     10  290.0  300.0  291.0\n"
        "  850.0   1500    4.0   -2.0     65   3.00    360     20  295.0  303.0  295.5\n"
        "  700.0   3000   -6.0  -12.0     60   0.00     90      0  300.0  301.0  300.0\n"
        "</PRE><H3>Station information and sounding indices</H3><PRE>\n"
        "                         Station identifier: TEST\n");
    sounding *s = sounding_read(p, u, 1, err, sizeof err);
    CHECK(s != NULL, "a Wyoming listing reads: %s", err);
    if (!s)
        return;
    /* the level below the ground (PRES and HGHT only) is no level */
    CHECK(s->thermo.n == 3 && s->wind.n == 3, "3 levels, got %zu and %zu", s->thermo.n,
          s->wind.n);
    CHECK(s->thermo.line[0] == 8, "the first level is line 8, got %lu", s->thermo.line[0]);
    /* HGHT is geopotential: z = r_0 H / (r_0 - H) */
    CHECK_REL(s->thermo.z_m[1], 6356766.0 * 1500.0 / (6356766.0 - 1500.0), 1e-15,
              "geometric altitude of 1500 gpm");
    /* the density at a level: p / (R T_v), T_v with the mixing ratio */
    double r = 5e-3, tv = 283.15 * (1.0 + r / (18.015 / 28.9644)) / (1.0 + r);
    double t, pa, z0 = s->thermo.z_m[0];
    double rho = sounding_density(s, z0, &t, &pa);
    CHECK_REL(t, tv, 1e-14, "T_v at 500 gpm");
    CHECK_REL(pa, 95000.0, 1e-14, "p at 500 gpm");
    CHECK_REL(rho, 95000.0 / (R_AIR * tv), 1e-14, "density at 500 gpm");
    CHECK(s->humidity == 1, "the mixing ratio is used");
    /* halfway: T linear, ln p linear */
    double z1 = s->thermo.z_m[1], zm = 0.5 * (z0 + z1);
    double tv1 = 277.15 * (1.0 + 3e-3 / (18.015 / 28.9644)) / (1.0 + 3e-3);
    sounding_density(s, zm, &t, &pa);
    CHECK_REL(t, 0.5 * (tv + tv1), 1e-13, "T halfway");
    CHECK_REL(pa, sqrt(95000.0 * 85000.0), 1e-13, "p halfway (geometric mean)");
    /* the wind: from 270 deg at 10 kt blows toward the east */
    double e = NAN, n = NAN;
    CHECK(sounding_wind(s, z0, &e, &n) == 0, "wind at the first level");
    CHECK_REL(e, 10.0 * KT, 1e-14, "from 270: east");
    CHECK(fabs(n) < 1e-14, "from 270: no north component, got %g", n);
    CHECK(sounding_wind(s, z1, &e, &n) == 0 && fabs(e) < 1e-14, "from 360: no east, got %g", e);
    CHECK_REL(n, -20.0 * KT, 1e-14, "from 360: toward the south");
    /* halfway: the components' mean */
    sounding_wind(s, zm, &e, &n);
    CHECK_REL(e, 5.0 * KT, 1e-13, "east halfway");
    CHECK_REL(n, -10.0 * KT, 1e-13, "north halfway");
    /* outside: NaN and -1, and the coverage refused with the lines */
    CHECK(isnan(sounding_density(s, z0 - 1.0, NULL, NULL)), "below the sounding: NaN");
    CHECK(sounding_wind(s, s->wind.z_m[2] + 1.0, &e, &n) == -1, "above the wind: -1");
    CHECK(sounding_covers(s, &s->thermo, "temperature and pressure", z0, s->thermo.z_m[2],
                          err, sizeof err) == 0, "covers its own range");
    CHECK(sounding_covers(s, &s->thermo, "temperature and pressure", z0, 4000.0, err,
                          sizeof err) == -1, "4000 m is not covered");
    CHECK_CONTAINS(err, "w.txt:10: its temperature and pressure cover", "coverage message");
    CHECK_CONTAINS(err, "(lines 8 to 10)", "coverage message's lines");
    sounding_free(s);
}

/* The CSV in other units gives the SI values. */
static void csv_values(void)
{
    char err[512];
    const char *p = write_file("c.csv",
        "# a comment, then the header\n"
        "Altitude (ft), Pressure (inHg), Temperature (degF), wind speed (kt), "
        "wind_direction (deg), mixing_ratio [g/kg]\n"
        "1000, 29.0, 50, 10, 180, 4\n"
        "\n"
        "2000, 28.0, 41, , , 2\n"
        "3000, 27.0, 32, 20, 0, \n");
    sounding *s = sounding_read(p, u, 1, err, sizeof err);
    CHECK(s != NULL, "a CSV reads: %s", err);
    if (!s)
        return;
    CHECK(s->thermo.n == 3 && s->wind.n == 2, "3 and 2 levels, got %zu and %zu", s->thermo.n,
          s->wind.n);
    CHECK_REL(s->thermo.z_m[0], 304.8, 1e-15, "1000 ft");
    double t, pa;
    sounding_density(s, 304.8, &t, &pa);
    double tv = 283.15 * (1.0 + 4e-3 / (18.015 / 28.9644)) / (1.0 + 4e-3);
    CHECK_REL(t, tv, 1e-12, "50 degF with 4 g/kg");
    CHECK_REL(pa, 29.0 * 3386.389, 1e-14, "29 inHg");
    double e = NAN, n = NAN;
    sounding_wind(s, 304.8, &e, &n);
    CHECK_REL(n, 10.0 * KT, 1e-14, "from 180: toward the north");
    /* the wind's levels are the rows that have one: 1000 ft and 3000 ft */
    sounding_wind(s, 609.6, &e, &n);
    CHECK_REL(n, 0.5 * (10.0 - 20.0) * KT, 1e-12, "wind halfway between its own levels");
    sounding_free(s);
    /* a byte-order mark may open it (a spreadsheet's CSV); one inside a line may not */
    p = write_file("bom.csv", "\xEF\xBB\xBF" "altitude (m),pressure (hPa),temperature (K)\n"
                              "1000,900,280\n");
    s = sounding_read(p, u, 1, err, sizeof err);
    CHECK(s && s->thermo.n == 1, "a CSV opened by a byte-order mark: %s", err);
    sounding_free(s);
    p = write_file("bom2.csv", "altitude (m),pressure (hPa),temperature (K)\n"
                               "1000,900,\xEF\xBB\xBF" "280\n");
    s = sounding_read(p, u, 1, err, sizeof err);
    CHECK(s == NULL, "a byte-order mark inside a line is refused");
    CHECK_CONTAINS(err, "bom2.csv:2: a byte that is not printable text", "inner BOM");
    sounding_free(s);
    /* a CRLF file (a Windows export) and tabs as blanks read as the plain one */
    p = write_file("crlf.csv", "altitude (m),pressure (hPa),temperature (K)\r\n"
                               "1000,\t900,280\r\n2000,800,275\r\n");
    s = sounding_read(p, u, 1, err, sizeof err);
    CHECK(s && s->thermo.n == 2 && s->thermo.z_m[1] == 2000.0, "CRLF and a tab: %s", err);
    sounding_free(s);
    /* a listing from the top down reads the same */
    p = write_file("d.csv", "altitude (m),pressure (hPa),temperature (K)\n"
                            "2000,800,275\n1000,900,280\n");
    s = sounding_read(p, u, 1, err, sizeof err);
    CHECK(s && s->thermo.n == 2 && s->thermo.z_m[0] == 1000.0, "descending rows: %s", err);
    CHECK(s && s->humidity == 0, "dry without a mixing ratio");
    sounding_free(s);
}

/* The shipped examples: the same levels in two formats, and the standard
 * atmosphere within their rounding (0.1 hPa, 0.1 K). */
static void shipped(const char *root)
{
    char a[512], b[512], err[512];
    snprintf(a, sizeof a, "%s/conf/examples/standard-sounding.txt", root);
    snprintf(b, sizeof b, "%s/conf/examples/standard-sounding.csv", root);
    sounding *w = sounding_read(a, u, 1, err, sizeof err);
    CHECK(w != NULL, "the shipped listing reads: %s", err);
    sounding *c = sounding_read(b, u, 1, err, sizeof err);
    CHECK(c != NULL, "the shipped CSV reads: %s", err);
    if (!w || !c) {
        sounding_free(w);
        sounding_free(c);
        return;
    }
    CHECK(w->thermo.n == c->thermo.n && w->wind.n == c->wind.n && w->thermo.n == 49,
          "the same 49 levels, got %zu and %zu", w->thermo.n, c->thermo.n);
    double worst = 0.0, worst_wind = 0.0;
    for (double z = 0.0; z <= 12000.0; z += 37.0) {
        double rw = sounding_density(w, z, NULL, NULL), rc = sounding_density(c, z, NULL, NULL);
        double rs = chute_density_ussa1976(z);
        CHECK(rw == rc, "the two formats' density at %g m: %.17g and %.17g", z, rw, rc);
        worst = fmax(worst, fabs(rw / rs - 1.0));
        double e1, n1, e2, n2;
        sounding_wind(w, z, &e1, &n1);
        sounding_wind(c, z, &e2, &n2);
        worst_wind = fmax(worst_wind, fmax(fabs(e1 - e2), fabs(n1 - n2)));
    }
    /* 0.05 hPa in 193 hPa and 0.05 K in 216 K, and the interpolation of
     * a curved T(z) above 11 km: under 0.1 % */
    CHECK(worst < 1e-3, "the examples against the standard atmosphere: %.3g", worst);
    CHECK(worst_wind == 0.0, "the two formats' wind: %.3g m/s apart", worst_wind);
    sounding_free(w);
    sounding_free(c);
}

typedef struct refusal {
    const char *name, *body, *says;
} refusal;

static const refusal refusals[] = {
    {"no-hght.txt",
     "   PRES   TEMP   DRCT   SKNT\n    hPa      C    deg   knot\n  900.0   10.0     10      5\n",
     ":1: the listing has no HGHT column"},
    {"no-hght2.txt",
     "   PRES  HGHTX   TEMP\n    hPa     m      C\n  900.0    100   10.0\n",
     ":1: the listing's column 'HGHTX' is none of PRES HGHT"},
    {"no-wind.txt", /* a damaged header: MIXR DRCT SKNT run together */
     "   PRES   HGHT   TEMP  MSKNT\n    hPa     m      C   knot\n  900.0    100   10.0      5\n",
     ":1: the listing's column 'MSKNT' is none of"},
    {"no-drct.txt",
     "   PRES   HGHT   TEMP   SKNT\n    hPa     m      C   knot\n  900.0    100   10.0      5\n",
     ":1: the listing has no DRCT column"},
    {"units.txt",
     "   PRES   HGHT   TEMP   DRCT   SKNT\n    hPa     ft     C    deg   knot\n"
     "  900.0    100   10.0     10      5\n",
     ":2: column HGHT's unit 'ft': the listing gives it in m"},
    {"shifted.txt", W_HEAD /* DRCT's value moved one to the right: it crosses into SKNT */
     "  950.0    500   10.0                         270     10\n"
     "  679.1   3250   -6.1                         2  261     19\n",
     ":8: column DRCT's value '2' is not right-aligned under its name"},
    {"shifted2.txt", W_HEAD /* TEMP's value under DWPT's name */
     "  950.0    500          10.0                  270     10\n",
     ":7: a level with DWPT but no TEMP"},
    {"garbage.txt", W_HEAD /* an ignored column's cell is still a number or blank */
     "  950.0    500   10.0    5.0     70   5.00    270     10  29x.0  300.0  291.0\n",
     ":7: THTA '29x.0': expected a number"},
    {"beyond.txt", W_HEAD "  950.0    500   10.0                         270     10"
     "                       x\n", ":7: text after the listing's last column"},
    {"two.txt", W_HEAD "  950.0    500   10.0                         270     10\n"
     "</PRE>\n" W_HEAD "  950.0    500   10.0                         200     20\n",
     ":12: a second listing (the first's header is line 4): a file holds one sounding"},
    {"wide.txt", "   PRES   HGHT                              TEMP   DRCT   SKNT\n"
     "    hPa     m                                 C    deg   knot\n",
     ":1: the listing's column TEMP is wider than a listing's columns"},
    {"csv-hex.csv", "altitude (m),pressure (hPa),temperature (K)\n100,0x384,280\n",
     ":2: pressure '0x384': expected a number"},
    {"nonmono.txt", W_HEAD
     "  950.0    500   10.0                         270     10\n"
     "  900.0    400    8.0                         270     10\n"
     "  850.0    600    6.0                         270     10\n",
     ":8: altitude 400 gpm after 500 gpm (line 7): the altitudes must increase strictly"},
    {"down.txt", W_HEAD
     "  850.0    600    6.0                         270     10\n"
     "  900.0    400    8.0                         270     10\n",
     ":8: altitude 400 gpm after 600 gpm (line 7): the altitudes must increase strictly"},
    {"drct.txt", W_HEAD "  950.0    500   10.0                         361     10\n",
     ":7: wind direction 361 deg"},
    {"number.txt", W_HEAD "  950.0    500   1O.0                         270     10\n",
     ":7: TEMP '1O.0': expected a number"},
    {"header-only.txt", W_HEAD, "no level follows the listing's header"},
    {"csv-unit.csv", "altitude (ft),pressure (psi),temperature (K)\n1,2,3\n",
     ":1: column pressure: unit 'psi' is not one of Pa, hPa"},
    {"csv-name.csv", "altitude (ft),presure (hPa),temperature (K)\n1,2,3\n",
     ":1: unknown column 'presure'"},
    {"csv-nounit.csv", "altitude,pressure (hPa),temperature (K)\n1,2,3\n",
     ":1: column 'altitude': expected a name and its unit"},
    {"csv-twice.csv", "altitude (ft),altitude (m)\n1,2\n", ":1: column altitude given twice"},
    {"csv-noalt.csv", "pressure (hPa),temperature (K)\n900,280\n",
     ":1: expected one altitude column"},
    {"csv-fields.csv", "altitude (m),pressure (hPa),temperature (K)\n100,900\n",
     ":2: 2 fields, the header has 3"},
    {"csv-half-wind.csv", "altitude (m),wind_speed (kt),wind_direction (deg)\n100,5,\n",
     ":2: a wind speed without its direction"},
    {"csv-neg-speed.csv", "altitude (m),wind_speed (kt),wind_direction (deg)\n100,-5,10\n",
     ":2: wind speed"},
    {"csv-dup.csv", "altitude (m),pressure (hPa),temperature (K)\n100,900,280\n100,899,280\n",
     ":3: altitude 100 m after 100 m (line 2)"},
    {"csv-cold.csv", "altitude (m),pressure (hPa),temperature (K)\n100,900,-3\n",
     ":2: temperature -3 K"},
    {"csv-nothermo.csv", "altitude (m),wind_speed (kt),wind_direction (deg)\n100,5,10\n",
     "no level has both a temperature and a pressure"},
    {"csv-empty.csv", "# nothing\n\n", "empty: expected a header line"},
    {"csv-ctrl.csv", "altitude (m),pressure (hPa),temperature (K)\n100,900\x07,280\n",
     ":2: a byte that is not printable text"},
    {"csv-empty-num.csv", "altitude (m),pressure (hPa),temperature (K)\n100,+,280\n",
     ":2: pressure '+': expected a number"},
    {"csv-partial-num.csv", "altitude (m),pressure (hPa),temperature (K)\n100,900x,280\n",
     ":2: pressure '900x': expected a number"},
};

static void refused(void)
{
    char err[512];
    for (size_t i = 0; i < sizeof refusals / sizeof refusals[0]; i++) {
        const refusal *r = &refusals[i];
        const char *p = write_file(r->name, r->body);
        err[0] = '\0';
        sounding *s = sounding_read(p, u, 1, err, sizeof err);
        CHECK(s == NULL, "%s is refused", r->name);
        sounding_free(s);
        CHECK_CONTAINS(err, r->says, r->name);
        CHECK(strncmp(err, p, strlen(p)) == 0, "%s: the message starts with the file: %s",
              r->name, err);
    }
    /* a file that is not there, a directory */
    sounding *s = sounding_read("/nonexistent/sounding.txt", u, 1, err, sizeof err);
    CHECK(s == NULL, "a missing file is refused");
    CHECK_CONTAINS(err, "/nonexistent/sounding.txt: cannot open", "missing file");
    s = sounding_read(dir, u, 1, err, sizeof err);
    CHECK(s == NULL, "a directory is refused");
    CHECK_CONTAINS(err, "not a regular file", "a directory");
    /* a FIFO is refused, not waited on */
    char fifo[600];
    snprintf(fifo, sizeof fifo, "%s/fifo", dir);
    if (mkfifo(fifo, 0600) == 0) {
        s = sounding_read(fifo, u, 1, err, sizeof err);
        CHECK(s == NULL, "a FIFO is refused");
        CHECK_CONTAINS(err, "fifo: not a regular file", "a FIFO");
        sounding_free(s);
    }
    /* a wind profile needs no temperature */
    const char *p = write_file("wind.csv", "altitude (ft),wind_speed (kt),wind_direction (deg)\n"
                                           "0,5,10\n5000,15,30\n");
    s = sounding_read(p, u, 0, err, sizeof err);
    CHECK(s && s->wind.n == 2 && s->thermo.n == 0, "a wind profile: %s", err);
    CHECK(s && sounding_covers(s, &s->wind, "winds", 0.0, 1000.0, err, sizeof err) == 0,
          "covers 0 to 1000 m");
    CHECK(s && sounding_covers(s, &s->wind, "winds", 0.0, 1.0 + 5000 * 0.3048, err,
                               sizeof err) == -1, "not above 5000 ft");
    CHECK_CONTAINS(err, "wind.csv:3: its winds cover 0 m (0 ft) to 1524 m (5000 ft)", "wind coverage");
    sounding_free(s);
}

/* The [wind] section's layers and constant wind. */
static void layers(void)
{
    char err[256];
    double z[] = {0.0, 1000.0}, v[] = {5.0, 15.0}, from[] = {0.0, M_PI / 2.0};
    sounding *s = sounding_wind_layers(z, v, from, 2, err, sizeof err);
    double e = NAN, n = NAN;
    CHECK(s && sounding_wind(s, 500.0, &e, &n) == 0, "layers: inside");
    CHECK_REL(n, -2.5, 1e-14, "layers halfway: north");
    CHECK_REL(e, -7.5, 1e-14, "layers halfway: east");
    CHECK(s && sounding_wind(s, 1001.0, &e, &n) == -1, "layers: above the top");
    sounding_free(s);
    s = sounding_wind_layers(z, v, from, 1, err, sizeof err);
    CHECK(s && sounding_wind(s, 30000.0, &e, &n) == 0 && n == -5.0,
          "a constant wind holds at every altitude");
    CHECK(s && sounding_covers(s, &s->wind, "winds", -100.0, 1e5, err, sizeof err) == 0,
          "a constant wind covers every drop");
    sounding_free(s);
    double zb[] = {1000.0, 1000.0};
    s = sounding_wind_layers(zb, v, from, 2, err, sizeof err);
    CHECK(s == NULL, "repeated altitudes are refused");
    CHECK_CONTAINS(err, "must increase strictly", "repeated altitudes");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: test_sounding REPO_ROOT\n");
        return 2;
    }
    char err[256];
    u = units_open(err, sizeof err);
    if (!u || !mkdtemp(dir)) {
        fprintf(stderr, "test_sounding: %s\n", u ? "mkdtemp failed" : err);
        return 2;
    }
    wyoming_values();
    csv_values();
    shipped(argv[1]);
    refused();
    layers();
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "test_sounding: could not remove %s\n", dir);
    units_close(u);
    return check_summary("sounding");
}
