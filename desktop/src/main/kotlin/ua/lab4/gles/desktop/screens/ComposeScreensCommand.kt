package ua.lab4.gles.desktop.screens

import java.io.File
import picocli.CommandLine.Command
import picocli.CommandLine.Mixin
import picocli.CommandLine.Option
import picocli.CommandLine.Parameters
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.cli.HelpOption

/** The screen composer's command line (picocli, the [Cli] convention): two folders, then [composeScreens]. */
@Command(
    name = "screens",
    customSynopsis = ["ComposeScreensMain UI_DIR OUT_DIR   (run by ./lab4 screens)"],
    description = [
        "Step 2 of ./lab4 screens: puts the engine's frame, rendered headless on Mesa, under every <stem>.ui.png",
        "of UI_DIR (drawn by the app's Robolectric step, with its <stem>.json); writes <stem>.png and the JSON",
        "into OUT_DIR.",
        ""
    ]
)
class ComposeScreensCommand : Cli.Tool {
    @Parameters(index = "0", paramLabel = "UI_DIR", description = ["the UI pictures and specs of step 1"])
    lateinit var uiDir: File

    @Parameters(index = "1", paramLabel = "OUT_DIR", description = ["where the phone screens go"])
    lateinit var outDir: File

    @Mixin
    var help: HelpOption = HelpOption()

    override fun check() {
        require(uiDir.isDirectory) { "UI_DIR $uiDir is not a folder" }
    }

    override fun run() = composeScreens(uiDir, outDir)
}
