package ua.lab4.gles.app.screens

import java.io.File
import kotlin.system.exitProcess
import org.junit.runner.JUnitCore
import org.junit.runner.Request
import picocli.CommandLine.Command
import picocli.CommandLine.Mixin
import picocli.CommandLine.Option
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.cli.HelpOption
import ua.lab4.gles.cli.Size

/**
 * The phone-screen program's command line (picocli, the [Cli] convention) and its run: draws the phone screens
 * ([PhoneScreen]: the real Android UI laid out and drawn by Robolectric's native graphics, the GL view see-through)
 * for every mode, portrait and landscape, English and Ukrainian, plus the open workbench, into [out] as
 * `<stem>.ui.png` + `<stem>.json`; ComposeScreensMain (desktop) then renders the engine's frame under each.
 * Robolectric's Android runs only inside its JUnit runner, so [run] hosts [ScreensRun] in JUnit's core and exits
 * 0 when every screen was drawn, 1 (with the failures on stderr) when not.
 */
@Command(
    name = "screens",
    customSynopsis = ["./lab4 screens [--out DIR] [--device WxH] [--font SCALE]"],
    description = [
        "Draws the app's screens as a phone shows them: every mode in portrait and landscape, English and",
        "Ukrainian, and the open workbench, with the engine's frame under the real Android UI.",
        ""
    ]
)
class PhoneScreensCommand : Cli.Tool {
    @Option(names = ["--out"], paramLabel = "DIR", description = ["where the screens go (default out/screens)"])
    var out: File = File("out/screens")

    @Option(
        names = ["--device"],
        paramLabel = "WxH",
        description = [
            "the phone's portrait size in dp (default ${PhoneScreen.PHONE_WIDTH_DP}x${PhoneScreen.PHONE_HEIGHT_DP}; " +
                "e.g. 360x640, 600x960)"
        ]
    )
    var device: Size = Size(PhoneScreen.PHONE_WIDTH_DP, PhoneScreen.PHONE_HEIGHT_DP)

    @Option(
        names = ["--font"],
        paramLabel = "SCALE",
        description = ["the system font scale (default 1.0; Android allows up to 2.0)"]
    )
    var font: Float = 1f

    @Mixin
    var help: HelpOption = HelpOption()

    override fun check() {
        require(device.width in DP_SIDES && device.height in DP_SIDES) {
            "--device wants each side from ${DP_SIDES.first} to ${DP_SIDES.last} dp, not $device"
        }
        require(font in FONT_SCALES) { "--font wants a scale from 0.5 to 3, not $font" }
    }

    override fun run() {
        System.setProperty(ScreensRun.DIR, out.absolutePath)
        System.setProperty(ScreensRun.DEVICE, device.toString())
        System.setProperty(ScreensRun.FONT, font.toString())
        val result = JUnitCore().run(Request.aClass(ScreensRun::class.java))
        for (failure in result.failures) System.err.println("screens: ${failure.message}\n${failure.trace}")
        exitProcess(if (result.wasSuccessful()) 0 else 1)
    }

    private companion object {
        val DP_SIDES = 240..2000
        val FONT_SCALES = 0.5f..3f
    }
}
