package ua.lab4.gles.app.screens

import java.io.File
import org.junit.Assume.assumeTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.GraphicsMode
import ua.lab4.gles.engine.scene.Mode

/**
 * The screens program's work inside Robolectric's runner (ScreensMain hosts it): every mode's [PhoneScreen] in
 * portrait and landscape at the size and font scale the system properties [DEVICE] and [FONT] name, English and
 * Ukrainian, and the workbench (Pyramid, panel open, a probe on its front face), into the folder [DIR] names.
 * Not a test: Maven's surefire does not pick it up by name; Gradle's test task (Android Studio) does, and reports
 * it skipped, since it does nothing unless [DIR] is set.
 */
@RunWith(RobolectricTestRunner::class)
@GraphicsMode(GraphicsMode.Mode.NATIVE)
class ScreensRun {
    @Test
    fun `draw every screen`() {
        val dir = System.getProperty(DIR)
        assumeTrue("run by ./lab4 screens", !dir.isNullOrEmpty())
        val (w, h) = System.getProperty(DEVICE, "${PhoneScreen.PHONE_WIDTH_DP}x${PhoneScreen.PHONE_HEIGHT_DP}")
            .split("x").map { it.toInt() }
        val font = System.getProperty(FONT, "1.0").toFloat()
        for (language in listOf("en", "uk")) {
            for (landscape in listOf(false, true)) {
                val size = if (landscape) "w${h}dp-h${w}dp-land" else "w${w}dp-h${h}dp-port"
                RuntimeEnvironment.setQualifiers("$language-$size-xxhdpi")
                RuntimeEnvironment.setFontScale(font)
                val suffix = if (language == "en") "" else "-$language"
                val orientation = if (landscape) "landscape" else "portrait"
                for (mode in Mode.entries) {
                    PhoneScreen(
                        mode,
                        landscape
                    ).draw().save(File(dir!!), "${mode.fileStem}-$orientation$suffix", language)
                }
                PhoneScreen(Mode.PYRAMID, landscape, workbench = true).draw()
                    .save(File(dir!!), "workbench-$orientation$suffix", language)
            }
        }
    }

    companion object {
        const val DIR = "lab4.screens.dir"
        const val DEVICE = "lab4.screens.device"
        const val FONT = "lab4.screens.font"
    }
}
