/* The plain-C boundary between Motive and a plugin library.
 *
 * A plugin library exports exactly one C-linkage symbol, MOTIVE_PLUGIN_ENTRY
 * ("motive_plugin_entry"), a function taking nothing and returning a pointer
 * to a static motive_plugin_manifest.  Everything Motive needs to decide
 * whether it may use the library is in the first fields of that manifest, in
 * plain C types, so a library built against another API version can be read
 * and refused without touching anything else:
 *
 *   magic, api_version           checked first; a mismatch stops there
 *   manifest_size, template_size,
 *   param_size                   sizeof of the three structs as the plugin saw them
 *   fingerprint, fingerprint_text
 *                                hash and text of the build: compiler id and
 *                                version, libstdc++ ABI, Eigen version and
 *                                alignment settings, plugin_api version
 *
 * Write a manifest with MOTIVE_REGISTER_PLUGIN (register.h), never by hand;
 * the tests write some by hand to produce wrong ones on purpose.
 *
 * This header is C (and C++) so that the layout is fixed by the C ABI.
 */
#ifndef MOTIVE_PLUGIN_API_MANIFEST_H
#define MOTIVE_PLUGIN_API_MANIFEST_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised whenever a struct below or a C++ interface of plugin_api changes. */
#define MOTIVE_PLUGIN_API_VERSION 5u  /* 2: TerrainSubsystem::load_on; 3: DriverInputs::gear;
                                         4: ChassisConnector, rear_connector_R();
                                         5: the tracked ports (shoes, sprocket
                                            engagement, wheels, brake split);
                                            Subchassis, subchassis_beams */
#define MOTIVE_PLUGIN_API_VERSION_TEXT "5"
#define MOTIVE_PLUGIN_MAGIC 0x4D4F5456u /* "MOTV" */
#define MOTIVE_PLUGIN_ENTRY motive_plugin_entry
#define MOTIVE_PLUGIN_ENTRY_NAME "motive_plugin_entry"

/* Type of a parameter in a template's description. */
typedef enum motive_param_type {
  MOTIVE_PARAM_NUMBER = 0,     /* a JSON number */
  MOTIVE_PARAM_INTEGER = 1,    /* a whole number */
  MOTIVE_PARAM_BOOLEAN = 2,    /* true / false */
  MOTIVE_PARAM_VECTOR3 = 3,    /* [x, y, z] */
  MOTIVE_PARAM_QUATERNION = 4, /* [e0, e1, e2, e3], scalar first, as Chrono */
  MOTIVE_PARAM_TABLE = 5,      /* [[x, y], ...], x strictly increasing */
  MOTIVE_PARAM_STRING = 6,
  MOTIVE_PARAM_FILE = 7,       /* a string naming a data file (data search path) */
  MOTIVE_PARAM_OBJECT = 8,     /* { ... } with `children` as its keys */
  MOTIVE_PARAM_ARRAY = 9,      /* [ ... ] of objects with `children` as keys,
                                  or of numbers when children is empty */
  MOTIVE_PARAM_ANY = 10        /* anything; not checked (visualization, contact) */
} motive_param_type;

/* Bits of motive_param.flags. */
#define MOTIVE_PARAM_REQUIRED 1u      /* missing is an error */
#define MOTIVE_PARAM_HAS_MIN 2u       /* value (each component) >= min */
#define MOTIVE_PARAM_HAS_MAX 4u       /* value (each component) <= max */
#define MOTIVE_PARAM_EXCLUSIVE_MIN 8u /* with HAS_MIN: value > min */
#define MOTIVE_PARAM_EXCLUSIVE_MAX 16u

/* One parameter of a template, keyed as it stands in the config file. */
typedef struct motive_param {
  const char* key;          /* e.g. "Mass", "Unloaded Radius [m]", "Camber Angle (deg)" */
  uint32_t type;            /* motive_param_type */
  uint32_t flags;           /* MOTIVE_PARAM_* bits */
  const char* unit;         /* "kg", "m", "N m/rad", "" when dimensionless */
  const char* default_text; /* shown by `motive describe`; NULL when required or none */
  const char* meaning;      /* one line */
  double min, max;          /* with HAS_MIN / HAS_MAX */
  const struct motive_param* children; /* keys of an object, or of each array element */
  size_t num_children;
} motive_param;

/* Where a factory reports why it failed: a message, in UTF-8, copied by the
 * callee before it returns. */
typedef void (*motive_report_fn)(void* context, const char* message);

/* One template: what a config's ("Type", "Template") pair names.
 *
 * create: builds an instance from a config node.  `config` is a
 *   const motive::ConfigValue* (config.h), already validated against `params`;
 *   `context` is a const motive::CreateContext*.  Returns a motive::Subsystem*
 *   of the template's category, or NULL after calling report.  Never throws.
 * destroy: deletes what create returned, with the plugin's own allocator.
 */
typedef struct motive_template {
  const char* category; /* a config "Type": "Chassis", "Brake", ... (subsystem.h) */
  const char* name;     /* a config "Template": "RigidChassis" */
  const char* meaning;  /* one line */
  const motive_param* params;
  size_t num_params;
  void* (*create)(const void* config, const void* context, motive_report_fn report,
                  void* report_context);
  void (*destroy)(void* instance);
} motive_template;

typedef struct motive_plugin_manifest {
  uint32_t magic;         /* MOTIVE_PLUGIN_MAGIC */
  uint32_t api_version;   /* MOTIVE_PLUGIN_API_VERSION */
  uint32_t manifest_size; /* sizeof(motive_plugin_manifest) */
  uint32_t template_size; /* sizeof(motive_template) */
  uint32_t param_size;    /* sizeof(motive_param) */
  uint32_t reserved;
  uint64_t fingerprint;         /* motive_build_fingerprint(), fingerprint.h */
  const char* fingerprint_text; /* the text hashed into fingerprint */
  const char* plugin_name;
  const char* plugin_version;
  const motive_template* templates;
  size_t num_templates;
} motive_plugin_manifest;

typedef const motive_plugin_manifest* (*motive_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* MOTIVE_PLUGIN_API_MANIFEST_H */
