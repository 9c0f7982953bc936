@file:JvmName("ReportScreensMain")

package ua.lab4.gles.desktop.report

import java.io.File
import javax.imageio.ImageIO
import kotlin.system.exitProcess
import ua.lab4.gles.desktop.screens.ScreenSpec

/**
 * `./lab4 report --make-screens`, step 3 of 3: in DIR (the composed report screens), writes the letters N, L, R, V
 * at the probe's arrows on every `workbench-*.png` ([ProbeLabels]); a workbench screen whose JSON holds no probe
 * is one line on stderr and exit 1 (the probe figure would show unlabelled arrows and no table).
 */
fun main(args: Array<String>) {
    if (args.size != 1 || !File(args[0]).isDirectory) {
        System.err.println("usage: ReportScreensMain DIR")
        exitProcess(2)
    }
    val dir = File(args[0])
    for (json in dir.listFiles { f -> f.name.startsWith("workbench") && f.extension == "json" }.orEmpty()) {
        val png = File(dir, json.nameWithoutExtension + ".png")
        val (spec, tips) = try {
            ScreenSpec.read(json).let { it to ProbeLabels.required(it, json).second }
        } catch (e: IllegalArgumentException) {
            System.err.println("ReportScreensMain: ${e.message}")
            exitProcess(1)
        } catch (e: FigureException) {
            System.err.println("ReportScreensMain: ${e.message}")
            exitProcess(1)
        }
        ImageIO.write(ProbeLabels.label(ImageIO.read(png), tips, spec.density), "png", png)
        println("labelled ${(tips.keys - ProbeLabels.ORIGIN).joinToString(", ")} in $png")
    }
}
