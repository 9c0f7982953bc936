package ua.lab4.gles.desktop.bench

import java.io.File
import picocli.CommandLine.Command
import picocli.CommandLine.Mixin
import picocli.CommandLine.Model.CommandSpec
import picocli.CommandLine.Option
import picocli.CommandLine.Spec
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.cli.HelpOption
import ua.lab4.gles.cli.Size
import ua.lab4.gles.desktop.gl.HeadlessRenderer.Companion.PHONE_HEIGHT
import ua.lab4.gles.desktop.gl.HeadlessRenderer.Companion.PHONE_SIZE
import ua.lab4.gles.desktop.gl.HeadlessRenderer.Companion.PHONE_WIDTH

/**
 * `./lab4 bench`'s command line (picocli, the [Cli] convention): parsed and checked into a [BenchRequest]. Its
 * description names the workbench switches it times ([BenchSwitch.entries]), so it is set in [describe].
 */
@Command(name = "bench", customSynopsis = ["./lab4 bench [--size WxH] [--frames N] [--out FILE]"])
class BenchCommand : Cli.Tool {
    /** picocli hands over this command's spec: the description, with the switches. */
    @Spec
    fun describe(spec: CommandSpec) {
        val text = "Per mode, headless on Mesa (llvmpipe: a CPU rasteriser, its figures say nothing about a phone's " +
            "GPU), glFinish after every frame: GL and draw calls of a steady frame, bytes allocated per steady frame " +
            "(B/frame; B/probe with the vector probe shown), steady ms (median, min, max), the first frame on a " +
            "fresh context (MESA_SHADER_CACHE_DISABLE=true, as ./lab4 bench sets it: a cold cache) and the first " +
            "after a mode switch, the frame against a full-screen pass of the same shader (fill x), and all-highp " +
            "against the shipped shaders interleaved frame by frame in one context (highp x). Then each workbench " +
            "switch per mode (a ${BenchSwitch.entries.joinToString(", ")}): GL calls and B/frame after it, the " +
            "steady frame before and after it, and the first frame after it (the median of 3 fresh contexts, each " +
            "switched after N untimed frames). Prints the tables and writes FILE."
        spec.usageMessage().description(*(Cli.wrap(text) + "").toTypedArray())
    }

    @Option(names = ["--size"], paramLabel = "WxH", description = ["the frame size in pixels (default $PHONE_SIZE)"])
    var size: Size = Size(PHONE_WIDTH, PHONE_HEIGHT)

    @Option(
        names = ["--frames"],
        paramLabel = "N",
        description = ["steady frames per figure, ${BenchRequest.MIN_FRAMES}-${BenchRequest.MAX_FRAMES} (default 60)"]
    )
    var frames: Int = 60

    @Option(names = ["--out"], paramLabel = "FILE", description = ["the JSON written (default out/bench.json)"])
    var out: File = File("out/bench.json")

    @Mixin
    var help: HelpOption = HelpOption()

    /** The request these options make; throws IllegalArgumentException with one line when out of range. */
    fun request(): BenchRequest = BenchRequest(size.width, size.height, frames, out)

    override fun check() {
        request()
    }

    override fun run() = runBench(request())
}
