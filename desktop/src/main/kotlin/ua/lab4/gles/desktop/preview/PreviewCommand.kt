package ua.lab4.gles.desktop.preview

import picocli.CommandLine.Command
import picocli.CommandLine.Mixin
import picocli.CommandLine.Model.CommandSpec
import picocli.CommandLine.Option
import picocli.CommandLine.Spec
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.cli.HelpOption
import ua.lab4.gles.cli.Size

/**
 * `./lab4 preview`'s command line (picocli, the [Cli] convention): the window size, then [runPreview]. Its description
 * names the workbench keys ([WorkbenchKeys.SUMMARY], built from the option declarations), so it is set in [describe].
 */
@Command(name = "preview", customSynopsis = ["./lab4 preview [--size WxH]"])
class PreviewCommand : Cli.Tool {
    /** picocli hands over this command's spec: the description, with the keys. */
    @Spec
    fun describe(spec: CommandSpec) {
        spec.usageMessage().description(
            "Opens a desktop window running the app's renderer (GLFW, OpenGL ES 3.2 through EGL; it needs a display:",
            "xvfb-run -a ./lab4 preview without one). The mouse is the touch screen: drag to move the light " +
                "(Nine Cubes:",
            "turn and fly); drag in the right edge strip (or right-drag, wheel) for the light's height or the pitch.",
            "Keys: 1-4 the modes; Esc quits; the workbench:",
            "  " + WorkbenchKeys.SUMMARY + ".",
            "The probe's numbers are printed when it is placed and when they change.",
            ""
        )
    }

    @Option(
        names = ["--size"],
        paramLabel = "WxH",
        description = ["the window size in screen pixels (default ${DEFAULT_WIDTH}x$DEFAULT_HEIGHT)"]
    )
    var size: Size = Size(DEFAULT_WIDTH, DEFAULT_HEIGHT)

    @Mixin
    var help: HelpOption = HelpOption()

    override fun run() = runPreview(size.width, size.height)
}
