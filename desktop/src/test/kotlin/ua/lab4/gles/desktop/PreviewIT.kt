package ua.lab4.gles.desktop

import java.io.File
import java.util.concurrent.TimeUnit
import kotlin.math.abs
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.gl.RgbaImage

/**
 * `./lab4 preview` end to end, as a user would drive it: a virtual X display (Xvfb), the preview window, keys and a
 * mouse drag sent with xdotool, screenshots of the display with ImageMagick's `import`. Run by failsafe
 * (`mvn verify`); needs the Debian packages xvfb, xdotool, imagemagick (`./lab4 test` installs them).
 */
@ExtendWith(NeedsVirtualDisplay::class)
class PreviewIT {
    private val processes = mutableListOf<Process>()
    private lateinit var display: String

    private fun tool(name: String, pkg: String) = RequiredTools.executable(name)
        ?: error("$name not found: install the Debian package $pkg (./lab4 setup)")

    private fun run(vararg command: String): String {
        val p = ProcessBuilder(*command).redirectErrorStream(true).apply { environment()["DISPLAY"] = display }.start()
        val out = p.inputStream.bufferedReader().readText()
        check(p.waitFor(30, TimeUnit.SECONDS)) { "${command[0]} timed out" }
        return out.trim()
    }

    private fun <T> poll(what: String, seconds: Int = 20, probe: () -> T?): T {
        val end = System.nanoTime() + seconds * 1_000_000_000L
        while (System.nanoTime() < end) {
            probe()?.let { return it }
            Thread.sleep(100)
        }
        error("timed out after $seconds s waiting for $what")
    }

    private fun screenshot(name: String): RgbaImage {
        val file = File(ImageDiff.outputDir, "preview-$name.png").absoluteFile
        file.parentFile.mkdirs()
        run(tool("import", "imagemagick"), "-window", "root", file.path)
        return RgbaImage.loadPng(file)
    }

    /** Centre of the light point (white, the Diffuse light's own colour, a 15-px disc) in a screenshot, or null. */
    private fun lightPoint(image: RgbaImage): Pair<Float, Float>? {
        val hits = (0 until image.width * image.height).filter {
            ImageDiff.channelError(image.pixels[it], 0xFFFFFF) <= 2
        }
        if (hits.size < 100) return null
        val xs = hits.map { it % image.width }
        val ys = hits.map { it / image.width }
        return (xs.min() + xs.max() + 1) / 2f to (ys.min() + ys.max() + 1) / 2f
    }

    @Test
    fun `keys pick the modes, a drag puts the light under the cursor, workbench keys and the probe work, Esc quits`() {
        val xvfb = tool("Xvfb", "xvfb")
        val xdotool = tool("xdotool", "xdotool")
        // A free display: no lock and no (possibly stale) socket left by an earlier run.
        val number = (90..140).first { !File("/tmp/.X$it-lock").exists() && !File("/tmp/.X11-unix/X$it").exists() }
        display = ":$number"
        try {
            processes += ProcessBuilder(xvfb, display, "-screen", "0", "800x1100x24", "-nolisten", "tcp")
                .redirectErrorStream(true).redirectOutput(
                    File(
                        ImageDiff.outputDir.apply {
                            mkdirs()
                        },
                        "xvfb.log"
                    )
                ).start()
            // Ready when a client can talk to it, not merely when its socket file appears.
            poll("the X display") {
                val probe = ProcessBuilder(xdotool, "getdisplaygeometry").redirectErrorStream(true)
                    .apply { environment()["DISPLAY"] = display }.start()
                probe.inputStream.readAllBytes()
                if (probe.waitFor(5, TimeUnit.SECONDS) && probe.exitValue() == 0) true else null
            }
            val java = File(System.getProperty("java.home"), "bin/java").path
            val preview = ProcessBuilder(
                java,
                "-cp",
                System.getProperty("java.class.path"),
                "ua.lab4.gles.desktop.preview.PreviewMain"
            )
                .redirectErrorStream(true).redirectOutput(File(ImageDiff.outputDir, "preview.log"))
                .apply { environment()["DISPLAY"] = display }.start()
            processes += preview
            val window =
                poll("the preview window") {
                    run(xdotool, "search", "--name", "Lab4_GLES").lines().firstOrNull { it.isNotBlank() }
                }
            fun title() = run(xdotool, "getwindowname", window)
            poll("the Diffuse title") { title().takeIf { it.contains("Diffuse lighting") } }

            run(xdotool, "mousemove", "270", "480")
            for ((key, name) in listOf(
                "2" to "Specular lighting",
                "3" to "Pyramid",
                "4" to "Nine Cubes",
                "1" to "Diffuse lighting"
            )) {
                run(xdotool, "key", key)
                poll("key $key -> $name") { title().takeIf { it.contains(name) } }
            }
            assertTrue(title().contains("drag: move light"), title())

            val start = poll("the light point") { lightPoint(screenshot("start")) }
            run(xdotool, "mousemove", "270", "480", "mousedown", "1")
            for (step in 1..4) run(xdotool, "mousemove", "${270 + 20 * step}", "${480 + 20 * step}")
            run(xdotool, "mouseup", "1")
            // Poll until the point stops moving (the last motion events may still be in flight), then check it.
            var last: Pair<Float, Float>? = null
            val moved = poll("the light to follow the drag and settle") {
                val now = lightPoint(screenshot("dragged"))
                now?.takeIf { abs(it.first - start.first) > 5f && it == last }.also { last = now }
            }
            assertEquals(350f, moved.first, 3f, "light point x under the cursor (window at the display's origin)")
            assertEquals(560f, moved.second, 3f, "light point y under the cursor")

            // The left button alone in the right edge strip: drag up raises the light, so its point moves up.
            run(xdotool, "mousemove", "530", "700", "mousedown", "1")
            for (step in 1..4) run(xdotool, "mousemove", "530", "${700 - 60 * step}")
            run(xdotool, "mouseup", "1")
            last = null
            val raised = poll("the light to rise with a one-button drag in the edge strip, and settle") {
                val now = lightPoint(screenshot("raised"))
                now?.takeIf { moved.second - it.second > 20f && it == last }.also { last = now }
            }
            assertTrue(abs(raised.first - moved.first) < 60f, "rising moves the point up, not sideways: $raised")

            // The workbench keys: a preset, a coefficient, then the probe on and a click on the quad.
            run(xdotool, "key", "5")
            poll("preset diffuse only in the title") { title().takeIf { it.contains("Cres = F(D)·(1.00·cosθ·C·Cp)") } }
            run(xdotool, "key", "q")
            poll("Ka up to 0.05") { title().takeIf { it.contains("Cres = F(D)·(0.05·Ca·Cp + 1.00·cosθ·C·Cp)") } }
            run(xdotool, "key", "p")
            poll("the probe on") { title().takeIf { it.contains("PROBE ON") } }
            val log = File(ImageDiff.outputDir, "preview.log")
            run(xdotool, "mousemove", "200", "650", "click", "1")
            val line = poll("the probe's numbers on the console") {
                log.readLines().firstOrNull { it.startsWith("probe: θ") }
            }
            assertTrue(line.contains("specular (0.00, 0.00, 0.00)"), "diffuse only: no specular term: $line")
            // The light's disc is still where it was (the white N arrow now shares its colour, so look there).
            val probed = screenshot("probed")
            val disc = probed[raised.first.toInt(), raised.second.toInt()] and 0xFFFFFF
            assertTrue(ImageDiff.channelError(disc, 0xFFFFFF) <= 2, "the light stayed: ${disc.toString(16)}")

            // + adds light 2: the title counts it, the probe prints a line per light; − takes it away again.
            run(xdotool, "key", "equal")
            poll("light 2 in the title") { title().takeIf { it.contains("2 lights, light 2 selected") } }
            poll("the probe's line for light 2") { log.readLines().firstOrNull { it.trim().startsWith("light 2: θ") } }
            run(xdotool, "key", "minus")
            poll("one light again") { title().takeIf { !it.contains("lights,") && it.contains("Diffuse lighting") } }

            run(xdotool, "key", "Escape")
            assertTrue(preview.waitFor(10, TimeUnit.SECONDS), "Esc closes the preview")
            assertEquals(0, preview.exitValue())
        } finally {
            processes.asReversed().forEach {
                it.destroy()
                it.waitFor(5, TimeUnit.SECONDS)
            }
        }
    }
}
