/* The Table 2 case through the FMI 2.0 C API, as an importer on the FMU's platform runs it:
 * one source for Windows (LoadLibrary, built with MinGW-w64, run under wine) and Linux
 * (dlopen), so that the two binaries of the FMU can be compared (tests/python/test_win64.py).
 *
 * It instantiates with the given resource URI, sets LP 3000 rev/min and HP = -1.7 x LP with
 * rub on from the linear steady state, initialises, and takes 200 communication steps of 1 ms
 * (0.2 s). Every 10 ms it prints the time, rub.contact and every Real output as one CSV row
 * (%.17g, so the text holds every bit). At 0.1 s it saves the FMU state and a serialized copy;
 * at 0.15 s it restores the deserialized copy, replays the 50 steps and requires every output
 * to be bit-identical to the first pass; then it runs on to 0.2 s, terminates and frees.
 * Any log message of status Warning or worse is a failure: it would mean, for one, that the
 * resource folder was not found (the bundled geometry then stands in with a warning).
 *
 * usage: driver LIBRARY FMU_DIR RESOURCE_URI    (FMU_DIR: the unpacked FMU)
 * exit status 0 on success, 1 on a failed check, 2 on a setup error.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

typedef void *Component;
typedef void *FmuState;
typedef unsigned int Vr;
typedef int Boolean;
enum { OK = 0, WARNING = 1 };
enum { COSIMULATION = 1 };
enum { MAX_OUTPUTS = 1024, STEPS = 200, EVERY = 10, SAVE_AT = 100, RESTORE_AT = 150 };

typedef void (*Logger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *env;
} Callbacks;

static Component (*Instantiate)(const char *, int, const char *, const char *, const Callbacks *,
                                Boolean, Boolean);
static void (*FreeInstance)(Component);
static int (*SetupExperiment)(Component, Boolean, double, double, Boolean, double);
static int (*EnterInitializationMode)(Component);
static int (*ExitInitializationMode)(Component);
static int (*Terminate)(Component);
static int (*GetReal)(Component, const Vr *, size_t, double *);
static int (*SetReal)(Component, const Vr *, size_t, const double *);
static int (*GetBoolean)(Component, const Vr *, size_t, Boolean *);
static int (*SetBoolean)(Component, const Vr *, size_t, const Boolean *);
static int (*GetString)(Component, const Vr *, size_t, const char **);
static int (*GetFMUstate)(Component, FmuState *);
static int (*SetFMUstate)(Component, FmuState);
static int (*FreeFMUstate)(Component, FmuState *);
static int (*SerializedFMUstateSize)(Component, FmuState, size_t *);
static int (*SerializeFMUstate)(Component, FmuState, char *, size_t);
static int (*DeSerializeFMUstate)(Component, const char *, size_t, FmuState *);
static int (*DoStep)(Component, double, double, Boolean);

static unsigned long failures;

static void logger(void *env, const char *name, int status, const char *category,
                   const char *message, ...) {
    char text[4096];
    va_list ap;
    (void)env;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message, ap);
    va_end(ap);
    if (status >= WARNING) {
        fprintf(stderr, "driver: %s logged status %d [%s]: %s\n", name ? name : "?", status,
                category ? category : "", text);
        failures++;
    }
}

#define EXPECT(call)                                                                           \
    do {                                                                                       \
        int got_ = (call);                                                                     \
        if (got_ != OK) {                                                                      \
            fprintf(stderr, "driver: line %d: %s returned %d\n", __LINE__, #call, got_);       \
            exit(1);                                                                           \
        }                                                                                      \
    } while (0)

static void *library;

static void *symbol(const char *name) {
#ifdef _WIN32
    void *p = (void *)GetProcAddress((HMODULE)library, name);
#else
    void *p = dlsym(library, name);
#endif
    if (!p) {
        fprintf(stderr, "driver: no symbol %s in the library\n", name);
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
    if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) {
        perror(path);
        exit(2);
    }
    text[n] = '\0';
    fclose(f);
    return text;
}

/* The value of attribute `attr` within [p, end), copied to out; 0 if absent. */
static int attribute(const char *p, const char *end, const char *attr, char *out, size_t size) {
    char key[64];
    const char *v, *q;
    snprintf(key, sizeof key, " %s=\"", attr);
    v = strstr(p, key);
    if (!v || v >= end)
        return 0;
    v += strlen(key);
    q = strchr(v, '"');
    if (!q || q >= end || (size_t)(q - v) >= size)
        return 0;
    memcpy(out, v, (size_t)(q - v));
    out[q - v] = '\0';
    return 1;
}

static Vr value_reference(const char *xml, const char *name) {
    char key[256];
    const char *p;
    snprintf(key, sizeof key, "name=\"%s\" valueReference=\"", name);
    p = strstr(xml, key);
    if (!p) {
        fprintf(stderr, "driver: no variable %s in modelDescription.xml\n", name);
        exit(2);
    }
    return (Vr)strtoul(p + strlen(key), NULL, 10);
}

static int n_outputs;
static Vr output_vr[MAX_OUTPUTS];
static char *output_name[MAX_OUTPUTS];

/* Every Real output, in the XML's order. */
static void find_outputs(const char *xml) {
    const char *p = xml;
    char name[256], vr[32], causality[32];
    while ((p = strstr(p, "<ScalarVariable ")) != NULL) {
        const char *end = strstr(p, "</ScalarVariable>");
        if (!end)
            break;
        if (attribute(p, end, "causality", causality, sizeof causality) &&
            strcmp(causality, "output") == 0 && strstr(p, "<Real") &&
            strstr(p, "<Real") < end) {
            if (n_outputs == MAX_OUTPUTS || !attribute(p, end, "name", name, sizeof name) ||
                !attribute(p, end, "valueReference", vr, sizeof vr)) {
                fprintf(stderr, "driver: cannot read the outputs of modelDescription.xml\n");
                exit(2);
            }
            output_name[n_outputs] = malloc(strlen(name) + 1);
            if (!output_name[n_outputs])
                exit(2);
            strcpy(output_name[n_outputs], name);
            output_vr[n_outputs] = (Vr)strtoul(vr, NULL, 10);
            n_outputs++;
        }
        p = end;
    }
    if (n_outputs == 0) {
        fprintf(stderr, "driver: no Real outputs in modelDescription.xml\n");
        exit(2);
    }
}

static void print_row(double t, Boolean contact, const double *y) {
    int i;
    printf("%.3f,%d", t, contact != 0);
    for (i = 0; i < n_outputs; i++)
        printf(",%.17g", y[i]);
    printf("\n");
}

int main(int argc, char **argv) {
    char *xml, path[4096], guid[128];
    const char *geometry_name = NULL;
    Component c;
    FmuState saved = NULL, copy = NULL;
    Vr speeds[2], flags[2], contact, geometry;
    const double w = 3000.0 * 3.14159265358979323846 / 30.0;
    const double speed_values[2] = {w, -1.7 * w};
    const Boolean on[2] = {1, 1};
    const Callbacks cb = {logger, NULL, NULL, NULL, NULL};
    static double y[MAX_OUTPUTS], at_restore[MAX_OUTPUTS];
    double h = 1e-3;
    size_t size = 0;
    char *bytes;
    Boolean touching = 0;
    int k, i, pass;

    if (argc != 4) {
        fprintf(stderr, "usage: %s LIBRARY FMU_DIR RESOURCE_URI\n", argv[0]);
        return 2;
    }
#ifdef _WIN32
    library = (void *)LoadLibraryA(argv[1]);
    if (!library) {
        fprintf(stderr, "driver: LoadLibrary(%s) failed: error %lu\n", argv[1],
                (unsigned long)GetLastError());
        return 2;
    }
#else
    library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "driver: %s\n", dlerror());
        return 2;
    }
#endif
    snprintf(path, sizeof path, "%s/modelDescription.xml", argv[2]);
    xml = read_file(path);
    if (!attribute(xml, xml + strlen(xml), "guid", guid, sizeof guid)) {
        fprintf(stderr, "driver: no guid in modelDescription.xml\n");
        return 2;
    }
    speeds[0] = value_reference(xml, "lp.speed");
    speeds[1] = value_reference(xml, "hp.speed");
    flags[0] = value_reference(xml, "solver.start_steady");
    flags[1] = value_reference(xml, "rub.enabled");
    contact = value_reference(xml, "rub.contact");
    geometry = value_reference(xml, "model.geometry");
    find_outputs(xml);
    free(xml);

    *(void **)&Instantiate = symbol("fmi2Instantiate");
    *(void **)&FreeInstance = symbol("fmi2FreeInstance");
    *(void **)&SetupExperiment = symbol("fmi2SetupExperiment");
    *(void **)&EnterInitializationMode = symbol("fmi2EnterInitializationMode");
    *(void **)&ExitInitializationMode = symbol("fmi2ExitInitializationMode");
    *(void **)&Terminate = symbol("fmi2Terminate");
    *(void **)&GetReal = symbol("fmi2GetReal");
    *(void **)&SetReal = symbol("fmi2SetReal");
    *(void **)&GetBoolean = symbol("fmi2GetBoolean");
    *(void **)&SetBoolean = symbol("fmi2SetBoolean");
    *(void **)&GetString = symbol("fmi2GetString");
    *(void **)&GetFMUstate = symbol("fmi2GetFMUstate");
    *(void **)&SetFMUstate = symbol("fmi2SetFMUstate");
    *(void **)&FreeFMUstate = symbol("fmi2FreeFMUstate");
    *(void **)&SerializedFMUstateSize = symbol("fmi2SerializedFMUstateSize");
    *(void **)&SerializeFMUstate = symbol("fmi2SerializeFMUstate");
    *(void **)&DeSerializeFMUstate = symbol("fmi2DeSerializeFMUstate");
    *(void **)&DoStep = symbol("fmi2DoStep");

    c = Instantiate("table2", COSIMULATION, guid, argv[3], &cb, 0, 0);
    if (!c) {
        fprintf(stderr, "driver: fmi2Instantiate returned NULL\n");
        return 1;
    }
    EXPECT(SetReal(c, speeds, 2, speed_values));
    EXPECT(SetBoolean(c, flags, 2, on));
    EXPECT(SetupExperiment(c, 0, 0.0, 0.0, 1, STEPS * h));
    EXPECT(EnterInitializationMode(c));
    EXPECT(ExitInitializationMode(c));
    EXPECT(GetString(c, &geometry, 1, &geometry_name));
    if (!geometry_name || strcmp(geometry_name, "default-geometry.json") != 0) {
        fprintf(stderr, "driver: model.geometry is %s\n", geometry_name ? geometry_name : "NULL");
        failures++;
    }

    printf("time,rub.contact");
    for (i = 0; i < n_outputs; i++)
        printf(",%s", output_name[i]);
    printf("\n");

    /* pass 0: 0 .. RESTORE_AT; pass 1: the replay from SAVE_AT, then on to STEPS. */
    k = 0;
    for (pass = 0; pass < 2; pass++) {
        int last = pass == 0 ? RESTORE_AT : STEPS;
        for (; k < last; k++) {
            if (pass == 0 && k == SAVE_AT) {
                EXPECT(GetFMUstate(c, &saved));
                EXPECT(SerializedFMUstateSize(c, saved, &size));
                bytes = malloc(size);
                if (!bytes)
                    return 2;
                EXPECT(SerializeFMUstate(c, saved, bytes, size));
                EXPECT(DeSerializeFMUstate(c, bytes, size, &copy));
                free(bytes);
            }
            EXPECT(DoStep(c, k * h, h, 1));
            EXPECT(GetReal(c, output_vr, (size_t)n_outputs, y));
            EXPECT(GetBoolean(c, &contact, 1, &touching));
            if (pass == 1 && k + 1 == RESTORE_AT) {
                for (i = 0; i < n_outputs; i++) {
                    if (memcmp(&y[i], &at_restore[i], sizeof y[i]) != 0) {
                        fprintf(stderr, "driver: replay: %s = %.17g, first pass %.17g\n",
                                output_name[i], y[i], at_restore[i]);
                        failures++;
                    }
                }
            }
            /* The replayed rows are not printed again. */
            if ((k + 1) % EVERY == 0 && (pass == 0 || k + 1 > RESTORE_AT))
                print_row((k + 1) * h, touching, y);
        }
        if (pass == 0) {
            memcpy(at_restore, y, sizeof y);
            /* Restore the deserialized copy (the saved state is freed unused: both paths). */
            EXPECT(SetFMUstate(c, copy));
            EXPECT(FreeFMUstate(c, &saved));
            EXPECT(FreeFMUstate(c, &copy));
            k = SAVE_AT;
        }
    }
    for (i = 0; i < n_outputs; i++) {
        if (!isfinite(y[i])) {
            fprintf(stderr, "driver: %s = %g at the end\n", output_name[i], y[i]);
            failures++;
        }
    }
    EXPECT(Terminate(c));
    FreeInstance(c);
    fflush(stdout);
    if (failures)
        fprintf(stderr, "driver: %lu failed checks\n", failures);
    return failures ? 1 : 0;
}
