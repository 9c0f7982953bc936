@file:JvmName("ComposeScreensMain")

package ua.lab4.gles.desktop.screens

import ua.lab4.gles.cli.Cli

/** `./lab4 screens`, step 2: [ComposeScreensCommand]'s folders, then [composeScreens]. */
fun main(args: Array<String>) = Cli.main(ComposeScreensCommand(), args)
