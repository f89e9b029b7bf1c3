/* Lifecycle cycles through the built shared library, as a C importer calls it: for valgrind
 * memcheck (scripts/memcheck). Each cycle instantiates, sets up, initialises and simulates the
 * Table 2 case (LP 3000 rev/min, eta = HP/LP = -1.7, rub on, from the linear steady state)
 * for 25 communication steps of 1 ms, and walks the error paths on the way: instantiation with
 * a bad GUID, no instance name or a bad resource location, an unknown value reference, a NaN
 * input, calls in the wrong state, corrupt serialized states, fmi2Reset in the middle of a run,
 * FMU state get / serialize / free / deserialize / set, and an FMU state left for
 * fmi2FreeInstance to free. Every status is checked; the exit status is 0 only if all were as
 * expected.
 *
 * usage: fmu_cycles LIBRARY.so modelDescription.xml CYCLES
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *Component;
typedef void *FmuState;
typedef unsigned int Vr;
typedef int Boolean;
enum { OK = 0, WARNING = 1, DISCARD = 2, ERROR = 3, FATAL = 4 };
enum { COSIMULATION = 1 };

typedef void (*Logger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *env;
} Callbacks;

/* The functions used, looked up by name. */
static Component (*Instantiate)(const char *, int, const char *, const char *, const Callbacks *,
                                Boolean, Boolean);
static void (*FreeInstance)(Component);
static int (*SetDebugLogging)(Component, Boolean, size_t, const char *const *);
static int (*SetupExperiment)(Component, Boolean, double, double, Boolean, double);
static int (*EnterInitializationMode)(Component);
static int (*ExitInitializationMode)(Component);
static int (*Terminate)(Component);
static int (*Reset)(Component);
static int (*GetReal)(Component, const Vr *, size_t, double *);
static int (*SetReal)(Component, const Vr *, size_t, const double *);
static int (*GetBoolean)(Component, const Vr *, size_t, Boolean *);
static int (*SetBoolean)(Component, const Vr *, size_t, const Boolean *);
static int (*GetString)(Component, const Vr *, size_t, const char **);
static int (*SetString)(Component, const Vr *, size_t, const char *const *);
static int (*GetFMUstate)(Component, FmuState *);
static int (*SetFMUstate)(Component, FmuState);
static int (*FreeFMUstate)(Component, FmuState *);
static int (*SerializedFMUstateSize)(Component, FmuState, size_t *);
static int (*SerializeFMUstate)(Component, FmuState, char *, size_t);
static int (*DeSerializeFMUstate)(Component, const char *, size_t, FmuState *);
static int (*DoStep)(Component, double, double, Boolean);
static int (*GetRealStatus)(Component, int, double *);

static unsigned long failures, messages;

static void logger(void *env, const char *name, int status, const char *category,
                   const char *message, ...) {
    char text[4096];
    va_list ap;
    (void)env;
    (void)name;
    (void)status;
    (void)category;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message, ap);
    va_end(ap);
    messages++;
}

#define EXPECT(call, want)                                                                     \
    do {                                                                                       \
        int got_ = (call);                                                                     \
        if (got_ != (want)) {                                                                  \
            fprintf(stderr, "cycle %d, line %d: %s returned %d, expected %d\n", cycle,         \
                    __LINE__, #call, got_, (want));                                            \
            failures++;                                                                        \
        }                                                                                      \
    } while (0)

#define CHECK(cond)                                                                            \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "cycle %d, line %d: %s is false\n", cycle, __LINE__, #cond);       \
            failures++;                                                                        \
        }                                                                                      \
    } while (0)

static void *symbol(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "fmu_cycles: no symbol %s in the library\n", name);
        exit(2);
    }
    return p;
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    char *text;
    long n;
    if (!f) {
        perror(path);
        exit(2);
    }
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    text = malloc((size_t)n + 1);
    if (fread(text, 1, (size_t)n, f) != (size_t)n) {
        perror(path);
        exit(2);
    }
    text[n] = '\0';
    fclose(f);
    return text;
}

/* The value reference of a variable: the attribute after `name="..."` in the XML. */
static Vr value_reference(const char *xml, const char *name) {
    char key[256];
    const char *p;
    snprintf(key, sizeof key, "name=\"%s\" valueReference=\"", name);
    p = strstr(xml, key);
    if (!p) {
        fprintf(stderr, "fmu_cycles: no variable %s in modelDescription.xml\n", name);
        exit(2);
    }
    return (Vr)strtoul(p + strlen(key), NULL, 10);
}

static void guid_of(const char *xml, char *out, size_t size) {
    const char *p = strstr(xml, "guid=\"");
    const char *end = p ? strchr(p + 6, '"') : NULL;
    if (!end || (size_t)(end - p - 6) >= size) {
        fprintf(stderr, "fmu_cycles: no guid in modelDescription.xml\n");
        exit(2);
    }
    memcpy(out, p + 6, (size_t)(end - p - 6));
    out[end - p - 6] = '\0';
}

int main(int argc, char **argv) {
    void *lib;
    char *xml;
    char guid[128];
    int cycles, cycle = 0;
    Vr speeds[2], steady, rub, geometry, outputs[3], contact;
    const double w = 3000.0 * 3.14159265358979323846 / 30.0;
    const double speed_values[2] = {w, -1.7 * w};
    const Callbacks cb = {logger, NULL, NULL, NULL, NULL};
    unsigned long contact_steps = 0;

    if (argc != 4) {
        fprintf(stderr, "usage: %s LIBRARY.so modelDescription.xml CYCLES\n", argv[0]);
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "fmu_cycles: %s\n", dlerror());
        return 2;
    }
    xml = read_file(argv[2]);
    cycles = atoi(argv[3]);
    guid_of(xml, guid, sizeof guid);
    speeds[0] = value_reference(xml, "lp.speed");
    speeds[1] = value_reference(xml, "hp.speed");
    steady = value_reference(xml, "solver.start_steady");
    rub = value_reference(xml, "rub.enabled");
    geometry = value_reference(xml, "model.geometry");
    outputs[0] = value_reference(xml, "disc[1].ux");
    outputs[1] = value_reference(xml, "rub.normal_force");
    outputs[2] = value_reference(xml, "model.vibration_energy");
    contact = value_reference(xml, "rub.contact");
    free(xml);

    *(void **)&Instantiate = symbol(lib, "fmi2Instantiate");
    *(void **)&FreeInstance = symbol(lib, "fmi2FreeInstance");
    *(void **)&SetDebugLogging = symbol(lib, "fmi2SetDebugLogging");
    *(void **)&SetupExperiment = symbol(lib, "fmi2SetupExperiment");
    *(void **)&EnterInitializationMode = symbol(lib, "fmi2EnterInitializationMode");
    *(void **)&ExitInitializationMode = symbol(lib, "fmi2ExitInitializationMode");
    *(void **)&Terminate = symbol(lib, "fmi2Terminate");
    *(void **)&Reset = symbol(lib, "fmi2Reset");
    *(void **)&GetReal = symbol(lib, "fmi2GetReal");
    *(void **)&SetReal = symbol(lib, "fmi2SetReal");
    *(void **)&GetBoolean = symbol(lib, "fmi2GetBoolean");
    *(void **)&SetBoolean = symbol(lib, "fmi2SetBoolean");
    *(void **)&GetString = symbol(lib, "fmi2GetString");
    *(void **)&SetString = symbol(lib, "fmi2SetString");
    *(void **)&GetFMUstate = symbol(lib, "fmi2GetFMUstate");
    *(void **)&SetFMUstate = symbol(lib, "fmi2SetFMUstate");
    *(void **)&FreeFMUstate = symbol(lib, "fmi2FreeFMUstate");
    *(void **)&SerializedFMUstateSize = symbol(lib, "fmi2SerializedFMUstateSize");
    *(void **)&SerializeFMUstate = symbol(lib, "fmi2SerializeFMUstate");
    *(void **)&DeSerializeFMUstate = symbol(lib, "fmi2DeSerializeFMUstate");
    *(void **)&DoStep = symbol(lib, "fmi2DoStep");
    *(void **)&GetRealStatus = symbol(lib, "fmi2GetRealStatus");

    for (cycle = 0; cycle < cycles; cycle++) {
        Component c, other;
        FmuState saved = NULL, copy = NULL, kept = NULL, rejected = NULL;
        size_t size = 0;
        char *bytes;
        double t = 0.0, y[3], nan = NAN, last = -1.0;
        Boolean on = 1, touching = 0;
        const char *name = NULL;
        Vr unknown = 100000;
        int k;

        /* Instantiation that must fail, or succeed with a warning. */
        CHECK(Instantiate("bad", COSIMULATION, "{not-the-guid}", NULL, &cb, 0, 0) == NULL);
        CHECK(Instantiate(NULL, COSIMULATION, guid, NULL, &cb, 0, 0) == NULL);
        CHECK(Instantiate("me", 0, guid, NULL, &cb, 0, 0) == NULL);
        other = Instantiate("remote", COSIMULATION, guid, "http://host/resources", &cb, 0, 1);
        CHECK(other != NULL);
        FreeInstance(other);
        /* A resource folder without the geometry file: the bundled default geometry serves,
         * with a warning. */
        other = Instantiate("missing", COSIMULATION, guid, "file:///nonexistent/resources/", &cb,
                            0, 0);
        CHECK(other != NULL);
        EXPECT(SetupExperiment(other, 0, 0.0, 0.0, 0, 0.0), OK);
        EXPECT(EnterInitializationMode(other), OK);
        EXPECT(ExitInitializationMode(other), OK);
        FreeInstance(other);
        /* A geometry file named by absolute path that does not exist: initialisation fails
         * with an error. */
        other = Instantiate("nofile", COSIMULATION, guid, NULL, &cb, 0, 0);
        CHECK(other != NULL);
        EXPECT(SetupExperiment(other, 0, 0.0, 0.0, 0, 0.0), OK);
        EXPECT(EnterInitializationMode(other), OK);
        name = "/nonexistent/geometry.json";
        EXPECT(SetString(other, &geometry, 1, &name), OK);
        EXPECT(ExitInitializationMode(other), ERROR);
        FreeInstance(other);
        name = NULL;

        c = Instantiate("cycle", COSIMULATION, guid, NULL, &cb, 0, cycle % 2);
        CHECK(c != NULL);
        if (!c)
            break;
        EXPECT(SetDebugLogging(c, cycle % 2, 0, NULL), OK);
        /* Wrong state: nothing changes. */
        EXPECT(DoStep(c, 0.0, 1e-3, 1), ERROR);
        EXPECT(ExitInitializationMode(c), ERROR);
        /* Bad values put the instance in the error state; fmi2Reset recovers. */
        EXPECT(SetReal(c, &unknown, 1, &nan), ERROR);
        EXPECT(Reset(c), OK);
        EXPECT(SetReal(c, speeds, 1, &nan), ERROR);
        EXPECT(Reset(c), OK);

        EXPECT(SetReal(c, speeds, 2, speed_values), OK);
        EXPECT(SetBoolean(c, &steady, 1, &on), OK);
        EXPECT(SetBoolean(c, &rub, 1, &on), OK);
        EXPECT(GetFMUstate(c, &kept), OK); /* left for fmi2FreeInstance */
        EXPECT(SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), OK);
        EXPECT(EnterInitializationMode(c), OK);
        EXPECT(ExitInitializationMode(c), OK);
        EXPECT(GetString(c, &geometry, 1, &name), OK);
        CHECK(name != NULL && strcmp(name, "default-geometry.json") == 0);

        for (k = 0; k < 25; k++) {
            if (k == 10) {
                /* Save, serialize, free, deserialize, set. */
                EXPECT(GetFMUstate(c, &saved), OK);
                EXPECT(GetFMUstate(c, &saved), OK); /* overwrite in place */
                EXPECT(SerializedFMUstateSize(c, saved, &size), OK);
                bytes = malloc(size);
                EXPECT(SerializeFMUstate(c, saved, bytes, size - 1), ERROR);
                EXPECT(SetFMUstate(c, saved), OK);
                EXPECT(SerializeFMUstate(c, saved, bytes, size), OK);
                EXPECT(FreeFMUstate(c, &saved), OK);
                CHECK(saved == NULL);
                /* Corrupt and truncated bytes: an error, and no state handed out. */
                bytes[size / 2] ^= 0x5a;
                EXPECT(DeSerializeFMUstate(c, bytes, size, &rejected), ERROR);
                CHECK(rejected == NULL);
                bytes[size / 2] ^= 0x5a;
                EXPECT(DeSerializeFMUstate(c, bytes, size / 3, &rejected), ERROR);
                CHECK(rejected == NULL);
                /* The error state: only a state restore or reset goes on. */
                EXPECT(DoStep(c, t, 1e-3, 1), ERROR);
                EXPECT(DeSerializeFMUstate(c, bytes, size, &copy), OK);
                free(bytes);
                EXPECT(SetFMUstate(c, copy), OK);
                EXPECT(FreeFMUstate(c, &copy), OK);
                EXPECT(FreeFMUstate(c, &copy), OK); /* NULL: nothing to do */
            }
            EXPECT(DoStep(c, t, 1e-3, 0), OK);
            t = (k + 1) * 1e-3;
            EXPECT(GetReal(c, outputs, 3, y), OK);
            CHECK(isfinite(y[0]) && isfinite(y[1]) && isfinite(y[2]));
            EXPECT(GetBoolean(c, &contact, 1, &touching), OK);
            contact_steps += touching != 0;
        }
        EXPECT(GetRealStatus(c, 2, &last), OK);
        CHECK(fabs(last - t) < 1e-12);
        /* Past the stop time; a fixed parameter after initialisation. */
        EXPECT(DoStep(c, t, 10.0, 1), ERROR);
        EXPECT(Reset(c), OK);
        EXPECT(SetBoolean(c, &steady, 1, &on), OK);
        EXPECT(SetReal(c, speeds, 2, speed_values), OK);
        EXPECT(SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        EXPECT(EnterInitializationMode(c), OK);
        EXPECT(ExitInitializationMode(c), OK);
        EXPECT(SetBoolean(c, &steady, 1, &on), ERROR);
        EXPECT(Reset(c), OK);
        EXPECT(SetReal(c, speeds, 2, speed_values), OK);
        EXPECT(SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        EXPECT(EnterInitializationMode(c), OK);
        EXPECT(ExitInitializationMode(c), OK);
        for (k = 0; k < 5; k++) {
            EXPECT(DoStep(c, k * 1e-3, 1e-3, 0), OK);
        }
        EXPECT(Terminate(c), OK);
        EXPECT(DoStep(c, 5e-3, 1e-3, 0), ERROR);
        FreeInstance(c);
        FreeInstance(NULL);
        (void)kept;
    }
    printf("fmu_cycles: %d cycles, %lu messages logged, disc 1 in contact after %lu of %d "
           "steps, %lu failed checks\n",
           cycles, messages, contact_steps, 25 * cycles, failures);
    dlclose(lib);
    return failures == 0 && (cycles == 0 || contact_steps > 0) ? 0 : 1;
}
