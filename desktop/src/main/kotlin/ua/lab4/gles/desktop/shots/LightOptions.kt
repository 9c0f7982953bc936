package ua.lab4.gles.desktop.shots

import org.joml.Vector3fc
import picocli.CommandLine.Option
import ua.lab4.gles.cli.Rgb
import ua.lab4.gles.cli.Xyz
import ua.lab4.gles.engine.lighting.Coefficient
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * `./lab4 shots`' lights past light 1 (a picocli mixin of [ShotsCommand]): `--light2 x,y,z` adds light 2 there,
 * `--light3` and `--light4` the next ones (in order: light 3 needs light 2), each with its hue (`--lightN-color`) and
 * intensity (`--lightN-intensity`) or the engine's own for a new light (its own hue, light 1's I). [lights] checks
 * them into [ExtraLight]s; a bad value or combination is one line ([IllegalArgumentException]) naming the flag.
 */
class LightOptions {
    @Option(names = ["--light2"], paramLabel = "x,y,z", description = ["adds light 2 there (modes 1-3)"])
    var light2: Xyz? = null

    @Option(names = ["--light2-color"], paramLabel = "r,g,b", description = ["light 2's colour, each channel 0-1"])
    var light2Color: Rgb? = null

    @Option(names = ["--light2-intensity"], paramLabel = "I", description = ["light 2's I, 0-5 (default light 1's)"])
    var light2Intensity: Float? = null

    @Option(names = ["--light3"], paramLabel = "x,y,z", description = ["adds light 3 there (needs --light2)"])
    var light3: Xyz? = null

    @Option(names = ["--light3-color"], paramLabel = "r,g,b", description = ["light 3's colour"])
    var light3Color: Rgb? = null

    @Option(names = ["--light3-intensity"], paramLabel = "I", description = ["light 3's I"])
    var light3Intensity: Float? = null

    @Option(names = ["--light4"], paramLabel = "x,y,z", description = ["adds light 4 there (needs --light3)"])
    var light4: Xyz? = null

    @Option(names = ["--light4-color"], paramLabel = "r,g,b", description = ["light 4's colour"])
    var light4Color: Rgb? = null

    @Option(names = ["--light4-intensity"], paramLabel = "I", description = ["light 4's I"])
    var light4Intensity: Float? = null

    /**
     * Lights 2, 3, 4 as given, in order. Throws IllegalArgumentException with one line when a light is skipped, a
     * colour or intensity comes without its light, an intensity is out of range, or [mode] places no lights by hand.
     */
    fun lights(mode: Mode?): List<ExtraLight> {
        val given = listOf(
            Triple(light2, light2Color, light2Intensity),
            Triple(light3, light3Color, light3Intensity),
            Triple(light4, light4Color, light4Intensity)
        )
        val lights = given.mapIndexedNotNull { k, (at, color, intensity) ->
            val n = k + 2
            require(at != null || (color == null && intensity == null)) {
                "--light$n-${if (color != null) "color" else "intensity"} needs --light$n x,y,z"
            }
            require(at == null || k == 0 || given[k - 1].first != null) { "--light$n needs --light${n - 1} first" }
            intensity?.let {
                require(Coefficient.INTENSITY.accepts(it)) {
                    "--light$n-intensity wants a number ${Coefficient.INTENSITY.range}, got ${Coefficient.plain(it)}"
                }
            }
            at?.let { ExtraLight(it.xyz, color?.rgb, intensity) }
        }
        if (lights.isNotEmpty() && mode != null) {
            require(addsLights(mode)) {
                "--light2: ${mode.fileStem} has one light, the camera's (lights 2-4 are for diffuse, specular, pyramid)"
            }
        }
        return lights
    }

    companion object {
        /** Whether [mode]'s scene takes lights past light 1 (its [ua.lab4.gles.engine.scene.SceneTraits.maxLights]). */
        fun addsLights(mode: Mode): Boolean = LightingLab().scenes.getValue(mode).traits.maxLights > 1
    }
}

/** A light past light 1 for `shots`: where it is, its hue (channels 0-1) and intensity, null for the engine's own. */
data class ExtraLight(val position: Vector3fc, val hue: Vector3fc? = null, val intensity: Float? = null)
