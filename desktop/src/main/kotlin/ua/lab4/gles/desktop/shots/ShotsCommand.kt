package ua.lab4.gles.desktop.shots

import java.io.File
import picocli.CommandLine.Command
import picocli.CommandLine.Mixin
import picocli.CommandLine.Option
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.cli.HelpOption
import ua.lab4.gles.cli.Pixel
import ua.lab4.gles.cli.Rgb
import ua.lab4.gles.cli.Size
import ua.lab4.gles.cli.Xyz
import ua.lab4.gles.desktop.gl.HeadlessRenderer.Companion.PHONE_HEIGHT
import ua.lab4.gles.desktop.gl.HeadlessRenderer.Companion.PHONE_SIZE
import ua.lab4.gles.desktop.gl.HeadlessRenderer.Companion.PHONE_WIDTH
import ua.lab4.gles.engine.lighting.Coefficient
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.scene.Mode

/** `./lab4 shots`'s command line (picocli, the [Cli] convention): parsed and checked into a [ShotRequest]. */
@Command(
    name = "shots",
    customSynopsis = ["./lab4 shots [OPTIONS]"],
    description = [
        "Renders every mode headless (EGL on Mesa) to DIR (default out/shots): diffuse.png, specular.png,",
        "pyramid.png, cubes.png and pyramid-t<seconds>.png frames, each with a .json of what was rendered.",
        "Workbench values apply after --preset; --ka, --kd, --ks and --shininess each switch their term on, --kq",
        "switches F(D) on above 0 and off at 0 (the app's sliders and the preview's keys do the same).",
        ""
    ]
)
class ShotsCommand : Cli.Tool {
    @Option(names = ["--out"], paramLabel = "DIR", description = ["the folder of the pictures (default out/shots)"])
    var out: File = File("out/shots")

    @Option(names = ["--size"], paramLabel = "WxH", description = ["the picture size in pixels (default $PHONE_SIZE)"])
    var size: Size = Size(PHONE_WIDTH, PHONE_HEIGHT)

    @Option(
        names = ["--light"],
        paramLabel = "x,y,z",
        description = ["light 1 placed here in every mode whose light is dragged (1-3)"]
    )
    var light: Xyz? = null

    @Mixin
    var extraLights: LightOptions = LightOptions()

    @Option(names = ["--time"], paramLabel = "SECONDS", description = ["the animation time (default 0.2)"])
    var time: Float = 0.2f

    @Option(
        names = ["--components"],
        description = [
            "also each mode's terms: <mode>-ambient, -diffuse, -specular (where the mode has them), -sum, and for " +
                "the attenuated modes the same without F(D) (-noF): the assignment's three-components figure"
        ]
    )
    var components: Boolean = false

    @Option(names = ["--gif"], description = ["also pyramid-turn.gif: one full turn (8 s) at 20 frames a second"])
    var gif: Boolean = false

    @Option(
        names = ["--mode"],
        paramLabel = "MODE",
        description = ["only that mode's picture (no pyramid-t frames): diffuse, specular, pyramid or cubes"]
    )
    var mode: String? = null

    @Option(
        names = ["--preset"],
        paramLabel = "NAME",
        description = [
            "diffuse-only (Ka 0, Kd 1, Ks 0), diffuse-ambient (0.5, 0.5, 0), all-three (0.5, 0.3, 0.2), mode (the " +
                "mode's own), cyan-on-yellow (diffuse only, a cyan light on a yellow surface)"
        ]
    )
    var preset: String? = null

    @Option(names = ["--ka"], paramLabel = "K", description = ["Ka, 0-1"])
    var ka: Float? = null

    @Option(names = ["--kd"], paramLabel = "K", description = ["Kd, 0-1"])
    var kd: Float? = null

    @Option(names = ["--ks"], paramLabel = "K", description = ["Ks, 0-1"])
    var ks: Float? = null

    @Option(names = ["--shininess"], paramLabel = "P", description = ["the Phong exponent p, 1-1000"])
    var shininess: Float? = null

    @Option(names = ["--kq"], paramLabel = "KQ", description = ["kq of F(D) = 1/(1 + kq·D²), 0-2 (0 = no F(D))"])
    var kq: Float? = null

    @Option(names = ["--intensity"], paramLabel = "I", description = ["the light's I, 0-5 (its C = colour x I)"])
    var intensity: Float? = null

    @Option(names = ["--light-color"], paramLabel = "r,g,b", description = ["the light's colour, each channel 0-1"])
    var lightColor: Rgb? = null

    @Option(
        names = ["--surface-color"],
        paramLabel = "r,g,b",
        description = ["replaces every object's own colour, each channel 0-1"]
    )
    var surfaceColor: Rgb? = null

    @Mixin
    var model: ModelOptions = ModelOptions()

    @Option(
        names = ["--probe"],
        paramLabel = "x,y",
        description = [
            "the vector probe at pixel (x, y), origin top-left: its numbers go to the JSON's \"probe\" object, its " +
                "arrows into the PNG (never over that pixel)"
        ]
    )
    var probe: Pixel? = null

    @Mixin
    var help: HelpOption = HelpOption()

    /** The request these options make; throws IllegalArgumentException with one line for a value out of range. */
    fun request(): ShotRequest {
        require(time.isFinite() && time >= 0f) { "--time wants seconds >= 0, got $time" }
        val given = mapOf(
            Coefficient.KA to ka,
            Coefficient.KD to kd,
            Coefficient.KS to ks,
            Coefficient.SHININESS to shininess,
            Coefficient.KQ to kq,
            Coefficient.INTENSITY to intensity
        )
        val coefficients = given.entries.mapNotNull { (k, v) -> v?.let { k to it } }.toMap()
        for ((k, v) in coefficients) {
            require(k.accepts(v)) {
                val option = "--" + k.name.lowercase() // --ka, --kd, --ks, --shininess, --kq, --intensity
                "$option wants a number ${k.range}, got ${Coefficient.plain(v)}"
            }
        }
        return ShotRequest(
            out = out,
            width = size.width,
            height = size.height,
            light = light?.xyz,
            lights = extraLights.lights(mode?.let(Mode::ofCliName)),
            time = time,
            components = components,
            gif = gif,
            mode = mode?.let {
                requireNotNull(Mode.ofCliName(it)) {
                    "--mode wants ${Mode.entries.joinToString("|") { m -> m.fileStem }}, got $it"
                }
            },
            preset = preset?.let {
                requireNotNull(LightingPreset.ofCliName(it)) {
                    "--preset wants ${LightingPreset.entries.joinToString("|") { p -> p.cliName }}, got $it"
                }
            },
            coefficients = coefficients,
            lightColor = lightColor?.rgb,
            surfaceColor = surfaceColor?.rgb,
            options = model.values(),
            probe = probe?.let { it.x to it.y }
        )
    }

    override fun check() {
        request()
    }

    override fun run() = renderShots(request())
}
