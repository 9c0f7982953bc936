package ua.lab4.gles.desktop

import java.io.File
import org.joml.Vector3f
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.scene.Mode

internal const val SHOTS_USAGE = """usage: ./lab4 shots [--out DIR] [--size WxH] [--light x,y,z] [--time SECONDS] [--components] [--gif]
                    [--mode diffuse|specular|pyramid|cubes] [--preset NAME] [--ka K] [--kd K] [--ks K]
                    [--shininess P] [--kq KQ] [--intensity I] [--light-color r,g,b] [--surface-color r,g,b]
                    [--probe x,y]
Renders every mode headless (EGL on Mesa) to DIR (default out/shots): diffuse.png, specular.png, pyramid.png,
cubes.png and pyramid-t<seconds>.png frames, each with a .json of what was rendered.
  --components  also each mode's terms: <mode>-ambient, -diffuse, -specular (where the mode has them), -sum, and
                for the attenuated modes the same without F(D) (-noF): the assignment's three-components figure
  --gif         also pyramid-turn.gif: one full turn (8 s) at 20 frames a second
  --mode M      only that mode's picture (no pyramid-t frames)
  --preset NAME diffuse-only (Ka 0, Kd 1, Ks 0), diffuse-ambient (0.5, 0.5, 0), all-three (0.5, 0.3, 0.2), mode
                (the mode's own), cyan-on-yellow (diffuse only, a cyan light on a yellow surface)
  --ka/--kd/--ks 0-1, each switches its term on; --shininess p 1-1000; --kq 0-2 (0 = no F(D), > 0 switches it on);
  --intensity I 0-5 (the light's C = colour x I); --light-color / --surface-color r,g,b each 0-1 (the surface colour
                replaces every object's own); applied after --preset
  --probe x,y   the vector probe at pixel (x, y), origin top-left: its numbers go to the JSON's "probe" object, its
                arrows into the PNG (never over that pixel)"""

/** Parsed command line of `./lab4 shots`: see [SHOTS_USAGE]. Workbench values are null when not given. */
data class ShotsOptions(
    val out: File = File("out/shots"),
    val width: Int = 1080,
    val height: Int = 2400,
    val light: List<Float>? = null,
    val time: Float = 0.2f,
    val components: Boolean = false,
    val gif: Boolean = false,
    val mode: Mode? = null,
    val preset: LightingPreset? = null,
    val ka: Float? = null,
    val kd: Float? = null,
    val ks: Float? = null,
    val shininess: Float? = null,
    val kq: Float? = null,
    val intensity: Float? = null,
    val lightColor: List<Float>? = null,
    val surfaceColor: List<Float>? = null,
    /** Probed pixel (x, y), origin top-left. */
    val probe: Pair<Int, Int>? = null
) {
    /** The modes to render: [mode] alone, or every mode. */
    val modes: List<Mode> get() = mode?.let { listOf(it) } ?: Mode.entries

    /** Whether any workbench value was given (else every scene draws its own defaults). */
    val changesLighting: Boolean
        get() = preset != null || listOf(ka, kd, ks, shininess, kq, intensity, lightColor, surfaceColor).any {
            it != null
        }

    /** [defaults] (a mode's own controls) with [preset] and then every given value applied. */
    fun controls(defaults: LightingControls): LightingControls {
        var c = preset?.applyTo(defaults, defaults) ?: defaults
        ka?.let { c = c.copy(ka = it, ambientOn = true) }
        kd?.let { c = c.copy(kd = it, diffuseOn = true) }
        ks?.let { c = c.copy(ks = it, specularOn = true) }
        shininess?.let { c = c.copy(shininess = it) }
        kq?.let { c = c.copy(kq = it, attenuationOn = it > 0f) }
        intensity?.let { c = c.copy(intensity = it) }
        lightColor?.let { (r, g, b) -> c = c.copy(lightColor = Vector3f(r, g, b)) }
        surfaceColor?.let { (r, g, b) -> c = c.copy(surfaceColor = Vector3f(r, g, b)) }
        return c
    }

    companion object {
        private val MODES = Mode.entries.associateBy { it.shotName() }

        /** Other spellings --mode takes (the enum's names, the menu's words). */
        private val MODE_ALIASES = Mode.entries.associateBy { it.name.lowercase().replace('_', '-') } +
            mapOf("nine-cubes" to Mode.NINE_CUBES, "ninecubes" to Mode.NINE_CUBES)

        /** Parses [args]; throws IllegalArgumentException with a readable one-line message (the usage for --help). */
        @Suppress("CyclomaticComplexMethod", "LongMethod")
        fun parse(args: Array<String>): ShotsOptions {
            var o = ShotsOptions()
            var i = 0
            fun value(): String = args.getOrNull(++i) ?: throw IllegalArgumentException("${args[i - 1]} needs a value")
            fun number(name: String, range: ClosedFloatingPointRange<Float>): Float {
                val v = value()
                val x = v.trim().toFloatOrNull()
                require(x != null && x.isFinite() && x in range) {
                    "$name wants a number ${range.start.plain()}-${range.endInclusive.plain()}, got $v"
                }
                return x
            }
            fun color(name: String): List<Float> {
                val v = value()
                val parts = v.split(",").map { it.trim().toFloatOrNull() }
                require(parts.size == 3 && parts.all { it != null && it.isFinite() && it in 0f..1f }) {
                    "$name wants r,g,b with each channel 0-1, got $v"
                }
                return parts.map { it!! }
            }
            while (i < args.size) {
                when (val a = args[i]) {
                    "--out" -> o = o.copy(out = File(value()))

                    "--size" -> {
                        val v = value()
                        val parts = v.lowercase().split("x").map { it.toIntOrNull() }
                        require(parts.size == 2 && parts.all { it != null && it in 16..8192 }) {
                            "--size wants WxH (16-8192 each), got $v"
                        }
                        o = o.copy(width = parts[0]!!, height = parts[1]!!)
                    }

                    "--light" -> {
                        val v = value()
                        val parts = v.split(",").map { it.trim().toFloatOrNull() }
                        require(parts.size == 3 && parts.all { it != null && it.isFinite() }) {
                            "--light wants x,y,z, got $v"
                        }
                        o = o.copy(light = parts.map { it!! })
                    }

                    "--time" -> {
                        val v = value()
                        val t = v.toFloatOrNull()
                        require(t != null && t.isFinite() && t >= 0f) { "--time wants seconds >= 0, got $v" }
                        o = o.copy(time = t)
                    }

                    "--components" -> o = o.copy(components = true)

                    "--gif" -> o = o.copy(gif = true)

                    "--mode" -> {
                        val v = value()
                        o = o.copy(
                            mode = requireNotNull(
                                MODES[v.lowercase()] ?: MODE_ALIASES[v.lowercase().replace('_', '-')]
                            ) {
                                "--mode wants ${MODES.keys.joinToString("|")}, got $v"
                            }
                        )
                    }

                    "--preset" -> {
                        val v = value()
                        val names = LightingPreset.entries.joinToString("|") { it.cliName }
                        o =
                            o.copy(
                                preset = requireNotNull(LightingPreset.ofCliName(v)) {
                                    "--preset wants $names, got $v"
                                }
                            )
                    }

                    "--ka" -> o = o.copy(ka = number(a, 0f..1f))

                    "--kd" -> o = o.copy(kd = number(a, 0f..1f))

                    "--ks" -> o = o.copy(ks = number(a, 0f..1f))

                    "--shininess" -> o = o.copy(
                        shininess = number(a, LightingControls.MIN_SHININESS..LightingControls.MAX_SHININESS)
                    )

                    "--kq" -> o = o.copy(kq = number(a, 0f..LightingControls.MAX_KQ))

                    "--intensity" -> o = o.copy(intensity = number(a, 0f..LightingControls.MAX_INTENSITY))

                    "--light-color" -> o = o.copy(lightColor = color(a))

                    "--surface-color" -> o = o.copy(surfaceColor = color(a))

                    "--probe" -> {
                        val v = value()
                        val parts = v.split(",").map { it.trim().toIntOrNull() }
                        require(parts.size == 2 && parts.all { it != null && it >= 0 }) {
                            "--probe wants a pixel x,y (whole numbers, origin top-left), got $v"
                        }
                        o = o.copy(probe = parts[0]!! to parts[1]!!)
                    }

                    "-h", "--help" -> throw IllegalArgumentException(SHOTS_USAGE)

                    else -> throw IllegalArgumentException("unknown option $a (./lab4 shots --help lists them)")
                }
                i++
            }
            o.probe?.let { (x, y) ->
                require(x < o.width && y < o.height) {
                    "--probe $x,$y is outside the ${o.width}x${o.height} picture"
                }
            }
            return o
        }

        private fun Float.plain(): String = if (this == toInt().toFloat()) toInt().toString() else toString()
    }
}
