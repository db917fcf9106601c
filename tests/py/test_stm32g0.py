"""The STM32G0B1RE image (Cortex-M0+, the q31 twin; part of `make test`, which builds it through
TEST_DEPS): hal/stm32g0/check_image.sh, what `make stm32g0-check` runs — vector table at
0x08000000 (16 + 32 words), initial SP at the top of SRAM, Thumb bits, no soft-float/libm symbol
and no FPU instruction, the q31 update linked and the float32 one not, no heap. A second test
shows the float check is not blind: the same nm filter flags an object that uses float."""
import subprocess
from pathlib import Path

from conftest import REPO

ELF = REPO / "build" / "m0p" / "coneatt-fw-g0.elf"
CHECK = REPO / "hal" / "stm32g0" / "check_image.sh"


def test_stm32g0_image_checks_pass():
    assert ELF.is_file(), "not built: %s (make %s)" % (ELF.relative_to(REPO), ELF.relative_to(REPO))
    p = subprocess.run([str(CHECK), str(ELF), "arm-none-eabi-"], capture_output=True, text=True,
                       timeout=120)
    print(p.stdout)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "stm32g0-check: 11 passed, 0 failed" in p.stdout
    assert "stm32g0 image: text" in p.stdout


def test_stm32g0_check_flags_a_float_image(tmp_path):
    src = tmp_path / "fl.c"
    src.write_text("float Reset_Handler(float a, float b);\n"
                   "float Reset_Handler(float a, float b) { return a * b + 1.0f; }\n")
    elf = tmp_path / "fl.elf"
    subprocess.run(["arm-none-eabi-gcc", "-mcpu=cortex-m0plus", "-mthumb", "-O2", "-nostartfiles",
                    "-Wl,--entry=Reset_Handler", "-o", str(elf), str(src), "-lgcc"], check=True,
                   capture_output=True, timeout=120)
    p = subprocess.run([str(CHECK), str(elf), "arm-none-eabi-"], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 1
    assert "FAIL no soft-float helper or libm function linked (nm): __aeabi_f" in p.stdout
