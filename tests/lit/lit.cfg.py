# lit configuration for the vboxc tool tests (RUN lines + FileCheck).
import os
import lit.formats

config.name = "vboxc"
config.test_format = lit.formats.ShTest(execute_external=False)
config.suffixes = [".vbox", ".test"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = config.vboxc_obj_root
config.excludes = ["Inputs", "lit.cfg.py", "lit.site.cfg.py.in"]

config.environment["PATH"] = os.pathsep.join(
    [config.vboxc_tools_dir, os.path.dirname(config.vboxc_filecheck), config.environment.get("PATH", "")])
config.substitutions.append(("%vboxc", os.path.join(config.vboxc_tools_dir, "vboxc")))
config.substitutions.append(("%FileCheck", config.vboxc_filecheck))
config.substitutions.append(("%examples", os.path.join(config.vboxc_source_dir, "examples")))
config.substitutions.append(("%inputs", os.path.join(os.path.dirname(__file__), "Inputs")))

# Tests share the cores with each other (lit and ctest run in parallel), so OpenMP threads
# that spin at barriers steal the time of the thread they wait for: push_ci on 2 threads took
# 24.5 s passive against over 150 s active at load 10 (docs/performance.md). Results do not
# depend on it.
config.environment["OMP_WAIT_POLICY"] = os.environ.get("OMP_WAIT_POLICY", "PASSIVE")
